package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.BufferedWriter;
import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/**
 * The scene limits leave room for any legitimate scene: a 50 MB file of 100 000 bodies (99 000
 * static eight-sided polygons on a grid, named, with coordinates written to 15 digits, and 1 000
 * discs falling onto them) loads, simulates, records with the file as the trace's attachment, and
 * replays from that attachment without divergence.
 */
class LargeSceneTest {
    private static final int STATIC_BODIES = 99_000;
    private static final int DISCS = 1_000;

    @TempDir
    Path dir;

    @Test
    void fiftyMegabyteSceneOfAHundredThousandBodiesRecordsAndReplays() throws IOException {
        Path scene = dir.resolve("large.json");
        write(scene);
        long size = Files.size(scene);
        assertTrue(size >= 50_000_000L && size <= TraceFiles.MAX_TEXT_BYTES, "scene of " + size + " bytes");
        Path trace = dir.resolve("large.mcap");
        CliRun sim = CliRun.run("sim", scene.toString(), "--updates", "2", "--out", trace.toString());
        assertEquals(ExitCode.OK, sim.code(), sim.err());
        CliRun replay = CliRun.run("replay", trace.toString());
        assertEquals(ExitCode.OK, replay.code(), replay.err());
        assertTrue(replay.out().contains("no divergence"), replay.out());
    }

    private static void write(Path file) throws IOException {
        try (BufferedWriter w = Files.newBufferedWriter(file, StandardCharsets.US_ASCII)) {
            w.write("{\"format\":\"crappy-scene\",\"version\":1,\"name\":\"large\",\"world\":{\"deltaT\":0.02,"
                    + "\"iterations\":1,\"substeps\":1},\"bodies\":[\n");
            for (int i = 0; i < STATIC_BODIES; i++) {
                double cx = (i % 400) * 3.0;
                double cy = -(i / 400) * 3.0;
                w.write("{\"name\":\"terrain-" + i + "\",\"type\":\"static\",\"position\":[" + num(cx) + "," + num(cy)
                        + "],\"angle\":0.0,\"friction\":0.5,\"shape\":{\"kind\":\"polygon\",\"vertices\":[");
                for (int k = 0; k < 8; k++) {
                    double a = Math.PI / 4 * k + 0.1234567;
                    w.write((k == 0 ? "" : ",") + "[" + num(Math.cos(a)) + "," + num(Math.sin(a)) + "]");
                }
                w.write("]}},\n");
            }
            for (int i = 0; i < DISCS; i++) {
                w.write("{\"name\":\"disc-" + i + "\",\"type\":\"dynamic\",\"position\":[" + num((i % 400) * 3.0) + ","
                        + num(2.0 + (i / 400) * 3.0) + "],\"shape\":{\"kind\":\"circle\",\"radius\":0.25}}"
                        + (i == DISCS - 1 ? "\n" : ",\n"));
            }
            w.write("]}\n");
        }
    }

    /** A coordinate written with 15 significant digits, as a tool exporting doubles would. */
    private static String num(double x) {
        return String.format(Locale.ROOT, "%.15e", x + 1e-13);
    }
}
