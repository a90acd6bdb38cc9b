package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.world.Preset;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * The presets against the committed study (docs/accuracy/results.csv): on every reference scene each
 * preset is on, or within 10 % of, the Pareto frontier (no stable point of the study without sleeping
 * — presets leave sleeping to the scene — is both more than 10 % cheaper and more than 10 % more
 * accurate: {@link FrontierDistance}), and each preset is
 * at least as accurate as every preset that costs less on that scene, errors below the scene's
 * resolution counting as equal. Reads the committed file, so it fails as soon as a regenerated
 * study stops supporting the presets.
 */
class PresetFrontierTest {
    /** One point of one scene, as the CSV has it. */
    record Point(String label, double cost, double error, boolean stable) {
    }

    static Map<String, List<Point>> study() throws IOException {
        Path root = Path.of(System.getProperty("spacetow.repo.root", "../.."));
        List<String> lines = Files.readAllLines(root.resolve("docs/accuracy/results.csv"), StandardCharsets.UTF_8);
        Map<String, List<Point>> byScene = new HashMap<>();
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",", -1);
            String label = String.join("/", f[2], f[3], f[4], f[5], f[6], f[7]) + (f[8].equals("off") ? "" : "+sleep");
            double error = Double.parseDouble(f[10]);
            boolean stable = f[13].equals("true") && Double.isFinite(error);
            byScene.computeIfAbsent(f[0], k -> new ArrayList<>()).add(new Point(label, Double.parseDouble(f[9]), error, stable));
        }
        return byScene;
    }

    private static Point preset(List<Point> points, Preset preset) {
        String label = Setting.of(preset).label();
        return points.stream().filter(p -> p.label().equals(label)).findFirst()
                .orElseThrow(() -> new AssertionError(label + " is not in the committed study"));
    }

    @Test
    void everyPresetIsWithinTenPercentOfTheFrontierOnEveryReferenceScene() throws IOException {
        Map<String, List<Point>> study = study();
        List<String> offFrontier = new ArrayList<>();
        for (Scenario scene : AccuracyStudy.referenceScenes()) {
            // a preset leaves sleeping to the scene, so the points with sleeping on are not its rivals
            List<Point> stable = study.get(scene.name()).stream().filter(p -> p.stable() && !p.label().endsWith("+sleep"))
                    .toList();
            double[] costs = stable.stream().mapToDouble(Point::cost).toArray();
            double[] errors = stable.stream().mapToDouble(Point::error).toArray();
            for (Preset preset : Preset.values()) {
                Point p = preset(study.get(scene.name()), preset);
                double distance = FrontierDistance.of(p.cost(), p.error(), costs, errors,
                        FrontierDistance.resolution(scene.name()));
                if (!p.stable() || distance > FrontierDistance.PRESET_LIMIT) {
                    offFrontier.add(scene.name() + ": " + preset.label() + " (" + p.cost() + " ns, " + p.error() + ") is "
                            + (p.stable() ? distance + " off the frontier" : "unstable"));
                }
            }
        }
        assertTrue(offFrontier.isEmpty(), String.join("\n", offFrontier));
    }

    @Test
    void everyPresetIsAtLeastAsAccurateAsEveryCheaperPresetOnEveryReferenceScene() throws IOException {
        Map<String, List<Point>> study = study();
        List<String> worse = new ArrayList<>();
        for (Scenario scene : AccuracyStudy.referenceScenes()) {
            double resolution = FrontierDistance.resolution(scene.name());
            for (Preset a : Preset.values()) {
                for (Preset b : Preset.values()) {
                    Point pa = preset(study.get(scene.name()), a);
                    Point pb = preset(study.get(scene.name()), b);
                    if (pb.cost() < pa.cost() && Math.max(pb.error(), resolution) < Math.max(pa.error(), resolution)) {
                        worse.add(scene.name() + ": " + a.label() + " (" + pa.error() + ") is less accurate than the cheaper "
                                + b.label() + " (" + pb.error() + ")");
                    }
                }
            }
        }
        assertTrue(worse.isEmpty(), String.join("\n", worse));
    }
}
