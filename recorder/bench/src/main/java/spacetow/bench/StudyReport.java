package spacetow.bench;

import crappy.world.Preset;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Comparator;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/**
 * Writes a study's results into a directory: {@code results.csv} (every point), {@code stages.csv}
 * (stage skipping), {@code results.md} (the tables docs/accuracy.md refers to) and one Pareto plot
 * per scene, {@code <scene>.png}, whole or not at all ({@link ReportFiles}).
 */
final class StudyReport {
    static final String CSV_HEADER = "scene,error_kind,integrator,iterations,substeps,velocity_passes,position_passes,"
            + "timing,sleep,ns_per_sim_s,error,energy_drift,max_penetration,stable,frontier,note";
    static final String STAGES_HEADER = "level,integrator,iterations,substeps,velocity_passes,position_passes,timing,"
            + "sleep,skipped_ns_per_sim_s,full_ns_per_sim_s,saving,identical";

    private final AccuracyStudy.Results results;

    StudyReport(AccuracyStudy.Results results) {
        this.results = results;
    }

    /** The files a study of {@code scenes} writes, in order: its tables, then a plot per scene. */
    static List<String> fileNames(List<String> scenes) {
        List<String> names = new ArrayList<>(List.of("results.csv", "stages.csv", "results.md"));
        for (String scene : scenes) {
            names.add(scene + ".png");
        }
        return names;
    }

    /** Writes every file into the {@code claimed} files ({@link #fileNames} of its scenes); returns the files written. */
    List<Path> writeTo(ReportFiles.Claimed claimed) throws IOException {
        Map<String, ReportFiles.Content> files = new LinkedHashMap<>();
        files.put("results.csv", ReportFiles.text(csv()));
        files.put("stages.csv", ReportFiles.text(stagesCsv()));
        files.put("results.md", ReportFiles.text(new StudyTables(results).markdown()));
        for (String scene : scenes()) {
            files.put(scene + ".png", out -> ParetoPlot.write(scene, pointsOf(scene), out));
        }
        return claimed.write(files);
    }

    List<String> scenes() {
        return results.points().stream().map(StudyPoint::scene).distinct().toList();
    }

    List<StudyPoint> pointsOf(String scene) {
        return results.points().stream().filter(p -> p.scene().equals(scene)).toList();
    }

    String csv() {
        StringBuilder sb = new StringBuilder(CSV_HEADER).append('\n');
        for (StudyPoint p : results.points()) {
            Outcome o = p.outcome();
            sb.append(String.format(Locale.ROOT, "%s,%s,%s,%.0f,%s,%s,%s,%s,%s,%s%n", p.scene(), p.errorKind(),
                    settingColumns(p.setting()), p.nsPerSimSecond(), number(o.error()), number(o.energyDrift()),
                    number(o.maxPenetration()),
                    o.stable(), p.frontier(), o.note()));
        }
        return sb.toString();
    }

    String stagesCsv() {
        StringBuilder sb = new StringBuilder(STAGES_HEADER).append('\n');
        for (StageCost s : results.stages()) {
            sb.append(String.format(Locale.ROOT, "%s,%s,%.0f,%.0f,%.3f,%s%n", s.level(), settingColumns(s.setting()),
                    s.skippedNs(), s.fullNs(), s.saving(), s.identical()));
        }
        return sb.toString();
    }

    /** The CSV columns integrator to sleep of a setting, e.g. {@code rk4,1,1,8,3,this,off}. */
    static String settingColumns(Setting s) {
        return String.format(Locale.ROOT, "%s,%d,%d,%d,%d,%s,%s", s.integratorLabel(), s.iterations(), s.substeps(),
                s.contacts().velocityPasses(), s.contacts().positionPasses(), s.timingLabel(),
                s.sleep().enabled() ? "on" : "off");
    }

    /** Four significant digits in plain or scientific notation; NaN and Infinity spelled out for the CSV. */
    static String number(double v) {
        if (Double.isNaN(v)) {
            return "NaN";
        }
        if (Double.isInfinite(v)) {
            return v > 0 ? "Infinity" : "-Infinity";
        }
        return String.format(Locale.ROOT, "%.4g", v);
    }

    /**
     * The point of {@code preset} in a scene's points, or null when the scene did not run it (a level
     * does not run a preset with other than the default contact settings).
     */
    static StudyPoint presetPoint(List<StudyPoint> points, Preset preset) {
        Setting s = Setting.of(preset);
        return points.stream().filter(p -> p.setting().equals(s)).findFirst().orElse(null);
    }

    static List<StudyPoint> frontierOf(List<StudyPoint> points) {
        return points.stream().filter(StudyPoint::frontier)
                .sorted(Comparator.comparingDouble(StudyPoint::nsPerSimSecond)).toList();
    }
}
