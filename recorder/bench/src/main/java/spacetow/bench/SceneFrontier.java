package spacetow.bench;

import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import crappy.world.WorldConfig;
import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * {@code spacetow bench frontier}: our settings on the bench scenes beside another engine's
 * measured points (Box2D v3's, committed by scripts/reference-engines/box2d.sh), one cost-against-
 * quality plot per scene, and for each reference point whether one of our settings dominates it:
 * no slower and no less accurate.
 *
 * <p>Our points are {@link SceneBenchmark#run} of each setting in {@link #settings}, with sleeping
 * off and on; the reference points are read, not run, so the plots can be redrawn anywhere and
 * the other engine's figures stay those of the machine and load they were measured at.
 */
public final class SceneFrontier {
    /**
     * The study's operating points beside the presets (docs/accuracy.md, "Operating points"): per
     * bench scene, the cheapest setting found that is no less accurate than Box2D v3 there —
     * pyramid (top drift at most 0.039 m), then rain (deepest overlap at most 0.44 m) with every
     * body simulated, then rain with sleeping on (the soft step at two sub-steps, whose pile falls
     * asleep where {@code sie/1/1/2/0/this}'s never does). The cave needs none: {@code fast --sleep}
     * already dominates Box2D there.
     */
    static final List<String> OPERATING_POINTS = List.of("sie/1/4/8/2/this", "sie/1/1/2/0/this", "soft/1/2/1/3/relax");

    /** One of our settings on a scene, as the command line spells it (e.g. {@code balanced --sleep}), and its measured line. */
    record Point(String label, SceneBenchmark.Result result) {
        boolean dominates(ReferencePoint r) {
            return result.microsPerUpdate() <= r.microsPerUpdate() && result.quality() <= r.quality();
        }
    }

    /** A setting to run, sleeping off and on: its label and its configuration with sleeping off. */
    private record Candidate(String label, WorldConfig config) {
    }

    private SceneFrontier() {
    }

    /**
     * Our settings: {@code fast}, {@code balanced} ({@link Preset#DEFAULT}) and the
     * {@link #OPERATING_POINTS}, not {@code accurate}, whose 25 collision passes per update would
     * take hours on rain; {@code quick}: {@code fast} only; then each of {@code extra} (study labels
     * such as {@code sie/1/1/4/1/this}) not already among them.
     */
    static List<Candidate> settings(boolean quick, List<String> extra) {
        Map<String, Candidate> byLabel = new LinkedHashMap<>();
        byLabel.put("fast", new Candidate("fast", SceneBenchmark.config(Preset.FAST, SleepSettings.OFF)));
        if (!quick) {
            byLabel.put("balanced", new Candidate("balanced", SceneBenchmark.config(Preset.DEFAULT, SleepSettings.OFF)));
        }
        List<String> labels = new ArrayList<>(quick ? List.of() : OPERATING_POINTS);
        labels.addAll(extra);
        for (String label : labels) {
            String l = label.strip();
            byLabel.putIfAbsent(l, new Candidate(l, SceneBenchmark.config(l, SleepSettings.OFF)));
        }
        return List.copyOf(byLabel.values());
    }

    /** Rejects a malformed setting label among {@code extra} before anything runs, naming what is wrong. */
    public static void checkSettings(List<String> extra) {
        settings(true, extra);
    }

    /**
     * Runs {@code scenes} at {@link #settings} (with {@code extra}), prints one line per point and
     * per reference point and one dominance line per reference point to {@code out}, and writes
     * {@code frontier.csv} and {@code <scene>.png} into {@code dir} (whole or not at all; earlier
     * files replaced only with {@code replace}). Returns the files written.
     */
    public static List<Path> run(List<String> scenes, List<ReferencePoint> reference, boolean quick, List<String> extra,
            Path dir, boolean replace, PrintWriter out) throws IOException {
        List<Candidate> settings = settings(quick, extra);
        List<String> names = new ArrayList<>(List.of("frontier.csv"));
        scenes.forEach(scene -> names.add(scene + ".png"));
        // Claimed before the scenes run: a file that cannot be written is refused before the work.
        try (ReportFiles.Claimed claimed = ReportFiles.claim(dir, replace, names)) {
            return claimed.write(files(scenes, measure(scenes, settings, reference, out), reference));
        }
    }

    /** Every scene at every setting, with and without sleeping, each point and dominance line printed to {@code out}. */
    private static List<Point> measure(List<String> scenes, List<Candidate> settings, List<ReferencePoint> reference,
            PrintWriter out) {
        List<Point> ours = new ArrayList<>();
        for (String scene : scenes) {
            for (Candidate c : settings) {
                for (boolean sleep : new boolean[] {false, true}) {
                    Point p = new Point(c.label() + (sleep ? " --sleep" : ""),
                            SceneBenchmark.run(scene, c.config().withSleep(sleep ? SleepSettings.ON : SleepSettings.OFF)));
                    out.println("ours " + p.label() + ": " + p.result().line());
                    out.flush();
                    ours.add(p);
                }
            }
            for (ReferencePoint r : reference) {
                if (r.scene().equals(scene)) {
                    out.println(r.label() + ": scene=" + scene + " " + r.fields());
                    out.println(dominance(r, ours));
                    out.flush();
                }
            }
        }
        return ours;
    }

    /**
     * {@code scene=<name> versus=<engine (sleeping on|off)> dominated_by=<settings, comma-separated, or none>}
     * for one reference point.
     */
    static String dominance(ReferencePoint r, List<Point> ours) {
        List<String> by = new ArrayList<>();
        for (Point p : ours) {
            if (p.result().scene().equals(r.scene()) && p.dominates(r)) {
                by.add(p.label());
            }
        }
        return "scene=" + r.scene() + " versus=" + r.label().replace(' ', '_') + " dominated_by="
                + (by.isEmpty() ? "none" : String.join(",", by).replace(' ', '_'));
    }

    private static Map<String, ReportFiles.Content> files(List<String> scenes, List<Point> ours,
            List<ReferencePoint> reference) {
        Map<String, ReportFiles.Content> files = new LinkedHashMap<>();
        files.put("frontier.csv", ReportFiles.text(csv(ours, reference, scenes)));
        for (String scene : scenes) {
            files.put(scene + ".png", out -> FrontierPlot.write(scene, ours, reference, out));
        }
        return files;
    }

    /** Every point, ours and the reference engine's, in the reference CSV's columns (engine crappy for ours). */
    static String csv(List<Point> ours, List<ReferencePoint> reference, List<String> scenes) {
        StringBuilder sb = new StringBuilder("engine,setting,scene,us_per_update,quality_name,quality\n");
        for (Point p : ours) {
            SceneBenchmark.Result r = p.result();
            sb.append(String.format(Locale.ROOT, "crappy,%s,%s,%.3f,%s,%.6f%n", p.label(), r.scene(), r.microsPerUpdate(),
                    r.qualityName(), r.quality()));
        }
        for (ReferencePoint r : reference) {
            if (scenes.contains(r.scene())) {
                sb.append(String.format(Locale.ROOT, "%s,sleeping %s,%s,%.3f,%s,%.6f%n", r.engine(), r.rest(), r.scene(),
                        r.microsPerUpdate(), SceneBenchmark.scene(r.scene()).qualityName(), r.quality()));
            }
        }
        return sb.toString();
    }
}
