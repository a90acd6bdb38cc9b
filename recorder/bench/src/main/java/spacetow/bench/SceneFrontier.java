package spacetow.bench;

import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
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
 * <p>Our points are {@link SceneBenchmark#run} of each preset in {@link #settings}, with sleeping
 * off and on; the reference points are read, not run, so the plots can be redrawn anywhere and
 * the other engine's figures stay those of the machine and load they were measured at.
 */
public final class SceneFrontier {
    /** One of our settings on a scene: a preset with sleeping off or on, and its measured line. */
    record Point(Preset preset, boolean sleep, SceneBenchmark.Result result) {
        /** As the command line spells the setting, e.g. {@code balanced --sleep}. */
        String label() {
            return (preset == Preset.DEFAULT ? "balanced" : preset.label()) + (sleep ? " --sleep" : "");
        }

        boolean dominates(ReferencePoint r) {
            return result.microsPerUpdate() <= r.microsPerUpdate() && result.quality() <= r.quality();
        }
    }

    private SceneFrontier() {
    }

    /** Our settings: {@code fast} and {@code balanced} ({@link Preset#DEFAULT}), not {@code accurate}, whose 200 iterations would take hours on rain; {@code quick}: {@code fast} only. */
    static List<Preset> settings(boolean quick) {
        return quick ? List.of(Preset.FAST) : List.of(Preset.FAST, Preset.DEFAULT);
    }

    /**
     * Runs {@code scenes}, prints one line per point and per reference point and one dominance line
     * per reference point to {@code out}, and writes {@code frontier.csv} and {@code <scene>.png}
     * into {@code dir} (whole or not at all; earlier files replaced only with {@code replace}).
     * Returns the files written.
     */
    public static List<Path> run(List<String> scenes, List<ReferencePoint> reference, boolean quick, Path dir,
            boolean replace, PrintWriter out) throws IOException {
        List<Point> ours = new ArrayList<>();
        for (String scene : scenes) {
            for (Preset preset : settings(quick)) {
                for (boolean sleep : new boolean[] {false, true}) {
                    Point p = new Point(preset, sleep,
                            SceneBenchmark.run(scene, preset, sleep ? SleepSettings.ON : SleepSettings.OFF));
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
        return write(scenes, ours, reference, dir, replace);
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

    private static List<Path> write(List<String> scenes, List<Point> ours, List<ReferencePoint> reference, Path dir,
            boolean replace) throws IOException {
        Map<String, ReportFiles.Content> files = new LinkedHashMap<>();
        files.put("frontier.csv", ReportFiles.text(csv(ours, reference, scenes)));
        for (String scene : scenes) {
            files.put(scene + ".png", out -> FrontierPlot.write(scene, ours, reference, out));
        }
        return ReportFiles.write(dir, replace, files);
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
