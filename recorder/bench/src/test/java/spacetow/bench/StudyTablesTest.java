package spacetow.bench;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.world.Preset;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The tables and plots of a study whose scenes ran different points: a reference scene with
 * same-iteration points, and a level with only some default-contacts points and no preset point.
 */
class StudyTablesTest {
    private static final Setting TUNED = new Setting(Integrator.RK4, 1, 1,
            new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION));
    private static final Setting BASE = new Setting(Integrator.RK4, 1, 1);

    private static AccuracyStudy.Results results() {
        List<StudyPoint> stack = new ArrayList<>();
        double cost = 1e5;
        for (Setting s : List.of(BASE, TUNED, Setting.of(Preset.FAST), Setting.of(Preset.DEFAULT),
                Setting.of(Preset.ACCURATE), StudyTables.ENGINE_DEFAULTS)) {
            stack.add(point("stack", "position_m", s, cost, 1e3 / cost));
            cost *= 2;
        }
        List<StudyPoint> level = List.of(point("level1", "divergence_m", BASE, 1e5, 0.5),
                point("level1", "divergence_m", StudyTables.ENGINE_DEFAULTS, 1e6, 0.1));
        List<StudyPoint> all = new ArrayList<>(AccuracyStudy.markFrontier(stack));
        all.addAll(AccuracyStudy.markFrontier(level));
        return new AccuracyStudy.Results(true, all, List.of());
    }

    private static StudyPoint point(String scene, String kind, Setting s, double cost, double error) {
        return new StudyPoint(scene, kind, s, cost, new Outcome(error, Double.NaN, 0.0, true, ""), false);
    }

    @Test
    void missingPointsAreDashesAndContactTableComparesTimings() {
        String md = new StudyTables(results()).markdown();
        assertTrue(md.contains("| level1 | divergence_m | – | – | – | – | – | – | 0.1000 | 1000 |\n"), md);
        assertTrue(md.contains("## What contact settings buy"), md);
        assertTrue(md.contains("| rk4/1/1/4/2/next error | rk4/1/1/4/2/this error | cost × | rk4/1/1/8/3/this error |"), md);
        // the tuned point costs twice the base and has half its error
        assertTrue(md.contains("| stack | 0.01000 | – | – | 0.005000 | 2.00 | – | – |"), md);
        assertTrue(md.contains("| level1 | 0.5000 | – | – | – | – |"), md);
    }

    @Test
    void presetsAgainstTheFrontierAreOnItOrMissing() {
        String md = new StudyTables(results()).markdown();
        // every stack point costs twice the one before and has half its error: all on the frontier
        assertTrue(md.contains("## Presets against the frontier"), md);
        assertTrue(md.contains("| stack | on | on | on |\n"), md);
        assertTrue(md.contains("| level1 | – | – | – |\n"), md);
    }

    @Test
    void plotsAreWrittenForScenesWithoutPresetPoints(@TempDir Path dir) throws IOException {
        StudyReport report = new StudyReport(results());
        for (String scene : report.scenes()) {
            Path png = dir.resolve(scene + ".png");
            try (java.io.OutputStream out = Files.newOutputStream(png)) {
                ParetoPlot.write(scene, report.pointsOf(scene), out);
            }
            assertTrue(Files.size(png) > 1000, scene);
        }
    }
}
