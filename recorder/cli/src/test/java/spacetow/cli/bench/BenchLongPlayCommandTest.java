package spacetow.cli.bench;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import java.util.List;
import org.junit.jupiter.api.Test;
import spacetow.cli.CliRun;
import spacetow.cli.ExitCode;

/** {@code spacetow bench long-play}: a row per reporting stretch, crashes counted, bad settings refused in one line. */
class BenchLongPlayCommandTest {
    @Test
    void aShortRunPrintsARowPerStretchWithItsCrashesAndDebris() {
        // 0.2 simulated minutes = 600 updates, a row every 300; a crash every 5 s = 250 updates, the first at about 173.
        CliRun r = run("bench", "long-play", "--minutes", "0.2", "--report-every", "0.1", "--crash-every", "5",
                "--max-debris", "6");
        assertEquals(ExitCode.OK, r.code(), r.err());
        List<String> lines = r.out().strip().lines().toList();
        assertTrue(lines.get(0).startsWith("long play: level1, 50 updates/s, a crash every 5.0 s (250 updates)"), r.out());
        assertTrue(lines.get(0).endsWith("debris bound 6 pieces, lifetime 180.0 s"), r.out());
        assertTrue(lines.get(1).contains("cpu ns/upd") && lines.get(1).contains("heap MiB"), r.out());
        assertEquals(6, lines.size(), r.out());
        String[] last = lines.get(3).trim().split("\\s+");
        assertEquals("600", last[1], r.out());
        assertEquals("2", last[2], "two crashes in 600 updates: " + r.out());
        assertEquals("6", last[6], "the bound holds: " + r.out());
        assertTrue(lines.get(4).matches("final state hash [0-9a-f]{16}"), r.out());
        assertTrue(lines.get(5).matches("trace: \\d+ bytes for 0\\.2 simulated minutes, \\d+ bytes per simulated minute"
                + " \\(default recording options\\)"), "the trace ends in the benchmark's state: " + r.out());
    }

    @Test
    void aShortLifetimeClearsEachWreckBeforeTheNext() {
        // Crashes at about updates 173 and 423; a 2 s lifetime (100 updates) clears each by about 273 and 523.
        CliRun r = run("bench", "long-play", "--minutes", "0.2", "--report-every", "0.1", "--crash-every", "5",
                "--debris-lifetime", "2");
        assertEquals(ExitCode.OK, r.code(), r.err());
        List<String> lines = r.out().strip().lines().toList();
        assertTrue(lines.get(0).endsWith("debris bound 30 pieces, lifetime 2.0 s"), r.out());
        assertEquals("0", lines.get(2).trim().split("\\s+")[6], "the first wreck has gone by update 300: " + r.out());
        assertEquals("0", lines.get(3).trim().split("\\s+")[6], "the second has gone by update 600: " + r.out());
        assertTrue(lines.get(5).endsWith("(default recording options)"), "the trace replays the same play: " + r.out());
    }

    @Test
    void aLifetimeOfZeroIsRefused() {
        CliRun r = run("bench", "long-play", "--debris-lifetime", "0");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --debris-lifetime must be > 0 and at most 86400 seconds but was 0.0", r.err().strip());
    }

    @Test
    void aCrashIntervalShorterThanTheFallIsRefused() {
        CliRun r = run("bench", "long-play", "--crash-every", "2");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --crash-every must be from 5 to 3600 seconds but was 2.0", r.err().strip());
    }
}
