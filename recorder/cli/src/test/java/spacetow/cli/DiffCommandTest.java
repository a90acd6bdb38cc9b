package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import com.fasterxml.jackson.databind.ObjectMapper;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.DivergentTraces;

/**
 * {@code spacetow diff} on the pendulum scene against the same scene with the bob started 1 ulp
 * higher: the error starts at about 1e-16 m and over 150 updates stays far below 1e-9 (a
 * pendulum is not chaotic), so 1e-9 is "within" and 1e-300 "beyond".
 */
class DiffCommandTest {
    static final int UPDATES = 150;

    @TempDir
    static Path dir;
    static Path a;
    static Path a2;
    static Path b;

    @BeforeAll
    static void record() throws IOException {
        String scene = Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("fixtures/scenes/pendulum.json")
                .toString();
        a = dir.resolve("a.mcap");
        a2 = dir.resolve("a2.mcap");
        b = dir.resolve("b.mcap");
        assertEquals(ExitCode.OK, run("sim", scene, "--updates", "" + UPDATES, "--out", a.toString()).code());
        assertEquals(ExitCode.OK, run("sim", scene, "--updates", "" + UPDATES, "--out", a2.toString()).code());
        DivergentTraces.pendulum(b, UPDATES);
    }

    @Test
    void identicalTracesExitZero() {
        CliRun r = run("diff", a.toString(), a2.toString());
        assertEquals(ExitCode.OK, r.code(), r.out() + r.err());
        assertTrue(r.out().startsWith("same (exact mode)"), r.out());
    }

    @Test
    void aPerturbationWithinTheToleranceIsTheSameOnlyInToleranceMode() {
        CliRun tolerant = run("diff", a.toString(), b.toString(), "--tolerance", "1e-9");
        assertEquals(ExitCode.OK, tolerant.code(), tolerant.out() + tolerant.err());
        assertTrue(tolerant.out().startsWith("same (tolerance mode)"), tolerant.out());
        CliRun exact = run("diff", a.toString(), b.toString());
        assertEquals(ExitCode.DIVERGED, exact.code(), exact.out() + exact.err());
        assertTrue(exact.out().contains("first numeric divergence: update 1 (t = 0.020 s), body "), exact.out());
        assertTrue(exact.out().contains("field y"), exact.out());
    }

    @Test
    void aPerturbationBeyondTheToleranceDiffers() {
        CliRun r = run("diff", a.toString(), b.toString(), "--tolerance", "position=1e-300", "--tolerance", "velocity=1e-9");
        assertEquals(ExitCode.DIVERGED, r.code(), r.out() + r.err());
        assertTrue(r.out().startsWith("traces differ (tolerance mode)"), r.out());
    }

    @Test
    void jsonIsValidAndNamesTheFirstDivergence() throws IOException {
        CliRun r = run("diff", a.toString(), b.toString(), "--json");
        assertEquals(ExitCode.DIVERGED, r.code());
        var json = new ObjectMapper().readTree(r.out());
        assertEquals("spacetow.diff/2", json.get("schema").asText());
        assertFalse(json.get("same").asBoolean());
        assertEquals(1, json.get("firstDivergence").get("update").asLong());
    }

    @Test
    void plotIsAPng() throws IOException {
        Path png = dir.resolve("error.png");
        CliRun r = run("diff", a.toString(), b.toString(), "--plot", png.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.err());
        byte[] head = Arrays.copyOf(Files.readAllBytes(png), 8);
        assertArrayEquals(new byte[] {(byte) 0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'}, head);
        try (java.util.stream.Stream<Path> files = Files.list(dir)) {
            assertTrue(files.noneMatch(p -> p.toString().endsWith(".partial")), "no partial plot left");
        }
    }

    @Test
    void badInputExitsTwoWithOneLine() {
        CliRun missing = run("diff", a.toString(), dir.resolve("nope.mcap").toString());
        assertEquals(ExitCode.BAD_INPUT, missing.code());
        assertEquals(1, missing.err().lines().count(), missing.err());
        assertTrue(missing.err().contains("nope.mcap: no such file"), missing.err());
        CliRun spec = run("diff", a.toString(), b.toString(), "--tolerance", "speed=1");
        assertEquals(ExitCode.BAD_INPUT, spec.code());
        assertTrue(spec.err().contains("field group must be one of position, angle, velocity, angularVelocity (or all)"
                + " but was 'speed'"), spec.err());
        CliRun negative = run("diff", a.toString(), b.toString(), "--tolerance", "-1");
        assertEquals(ExitCode.BAD_INPUT, negative.code());
        assertTrue(negative.err().contains("must be a finite number >= 0 but was -1.0"), negative.err());
    }
}
