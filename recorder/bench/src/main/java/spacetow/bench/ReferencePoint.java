package spacetow.bench;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;

/**
 * One measured point of another engine on a bench scene: its cost (CPU µs per update) and the
 * scene's quality figure, measured by the scene's own probe. Read from the committed CSV that
 * scripts/reference-engines/box2d.sh writes ({@code docs/accuracy/box2d-scenes.csv}), so the
 * frontier ({@link SceneFrontier}) puts the points beside ours without running the other engine.
 *
 * @param engine the engine's name, e.g. {@code box2d}
 * @param scene a bench scene name
 * @param rest {@code on} or {@code off}: the engine's resting-body optimisation (sleeping)
 * @param microsPerUpdate CPU µs per update
 * @param quality the scene's quality figure (smaller is better)
 */
public record ReferencePoint(String engine, String scene, String rest, double microsPerUpdate, double quality) {
    /** The CSV header line; lines starting with {@code #} are comments. */
    public static final String HEADER = "engine,scene,rest,us_per_update,quality_name,quality,asleep_at";

    /** {@code box2d (sleeping on)}. */
    public String label() {
        return engine + " (sleeping " + rest + ")";
    }

    /**
     * The points in {@code file}; a malformed line is rejected naming the file, line, value and
     * what was expected.
     */
    public static List<ReferencePoint> read(Path file) throws IOException {
        List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
        List<ReferencePoint> points = new ArrayList<>();
        boolean headerSeen = false;
        for (int i = 0; i < lines.size(); i++) {
            String line = lines.get(i).strip();
            if (line.isEmpty() || line.startsWith("#")) {
                continue;
            }
            String where = file + " line " + (i + 1);
            if (!headerSeen) {
                if (!line.equals(HEADER)) {
                    throw new IllegalArgumentException(where + ": header must be '" + HEADER + "' but was '" + line + "'");
                }
                headerSeen = true;
                continue;
            }
            points.add(parse(where, line));
        }
        return points;
    }

    private static ReferencePoint parse(String where, String line) {
        String[] f = line.split(",", -1);
        if (f.length != 7) {
            throw new IllegalArgumentException(where + ": expected 7 comma-separated fields but found " + f.length);
        }
        if (!SceneBenchmark.names().contains(f[1])) {
            throw new IllegalArgumentException(where + ": scene must be one of " + String.join(", ", SceneBenchmark.names())
                    + " but was " + f[1]);
        }
        if (!f[2].equals("on") && !f[2].equals("off")) {
            throw new IllegalArgumentException(where + ": rest must be on or off but was " + f[2]);
        }
        String expectedQuality = SceneBenchmark.scene(f[1]).qualityName();
        if (!f[4].equals(expectedQuality)) {
            throw new IllegalArgumentException(where + ": quality_name of scene " + f[1] + " must be " + expectedQuality
                    + " but was " + f[4]);
        }
        return new ReferencePoint(f[0], f[1], f[2], positive(where, "us_per_update", f[3]),
                positive(where, "quality", f[5]));
    }

    private static double positive(String where, String field, String text) {
        double v;
        try {
            v = Double.parseDouble(text);
        } catch (NumberFormatException e) {
            throw new IllegalArgumentException(where + ": " + field + " must be a number but was '" + text + "'");
        }
        if (!(v >= 0.0) || Double.isInfinite(v)) {
            throw new IllegalArgumentException(where + ": " + field + " must be >= 0 and finite but was " + text);
        }
        return v;
    }

    /** The figures as the frontier prints them. */
    String fields() {
        return String.format(Locale.ROOT, "us_per_update=%.1f quality=%.6f", microsPerUpdate, quality);
    }
}
