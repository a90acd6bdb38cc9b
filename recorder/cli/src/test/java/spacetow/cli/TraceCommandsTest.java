package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.DivergentTraces;

class TraceCommandsTest {
    @TempDir
    Path dir;

    private static Path repo(String relative) {
        String root = System.getProperty("spacetow.repo.root", "..");
        return Path.of(root).resolve(relative);
    }

    private Path sim(String name, int updates) {
        Path out = dir.resolve(name);
        CliRun r = run("sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "" + updates, "--out",
                out.toString(), "--keyframe-every", "40");
        assertEquals(ExitCode.OK, r.code(), r.err());
        return out;
    }

    @Test
    void simRecordsAndReplayMatches() {
        Path trace = sim("p.mcap", 120);
        assertTrue(Files.isRegularFile(trace));
        CliRun replay = run("replay", trace.toString());
        assertEquals(ExitCode.OK, replay.code(), replay.err());
        assertTrue(replay.out().contains(": OK (pendulum, updates 1..120, 120 states compared"), replay.out());
        CliRun from = run("replay", trace.toString(), "--from", "95");
        assertEquals(ExitCode.OK, from.code(), from.err());
        assertTrue(from.out().contains("updates 95..120, resumed at keyframe 80"), from.out());
    }

    @Test
    void recordPlaysALevelScriptAndInfoDescribesIt() {
        Path out = dir.resolve("l1.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt").toString(), "--out",
                out.toString(), "--foxglove");
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertTrue(r.out().startsWith("recorded level1: "), r.out());
        CliRun info = run("info", out.toString());
        assertEquals(ExitCode.OK, info.code(), info.err());
        assertTrue(info.out().contains("level:       level1 (level1.json, sha256 "), info.out());
        assertTrue(info.out().contains("crash 1"), info.out());
        assertTrue(info.out().contains("\"integrator\":\"SEMI_IMPLICIT_EULER\""), info.out());
        assertEquals(ExitCode.OK, run("replay", out.toString()).code());
    }

    @Test
    void presetSetsTheSolverKnobsTheTraceKeepsAndConfigEntriesWin() {
        Path fast = dir.resolve("fast.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt").toString(), "--out",
                fast.toString(), "--preset", "fast");
        assertEquals(ExitCode.OK, r.code(), r.err());
        CliRun info = run("info", fast.toString());
        assertTrue(info.out().contains("\"iterations\":2,\"substeps\":2,\"integrator\":\"RK4\",\"velocityPasses\":8,"
                + "\"positionPasses\":3,\"impulseTiming\":\"THIS_ITERATION\""), info.out());
        assertEquals(ExitCode.OK, run("replay", fast.toString()).code(), "a preset trace replays from its own config");

        Path scene = dir.resolve("accurate.mcap");
        CliRun s = run("sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "20", "--out", scene.toString(),
                "--preset", "accurate", "--config", "iterations=150");
        assertEquals(ExitCode.OK, s.code(), s.err());
        CliRun sceneInfo = run("info", scene.toString());
        assertTrue(sceneInfo.out().contains("\"iterations\":150,\"substeps\":2,\"integrator\":\"RK4\""), sceneInfo.out());
    }

    @Test
    void unknownPresetIsBadInputNamingTheChoices() {
        Path out = dir.resolve("x.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt").toString(), "--out",
                out.toString(), "--preset", "turbo");
        assertEquals(ExitCode.BAD_INPUT, r.code());
        assertEquals("spacetow: --preset: preset must be one of fast, balanced, accurate but was 'turbo'", r.err().strip());
        assertFalse(Files.exists(out));
    }

    @Test
    void aLevelFileRecordsAsTheShippedLevelDoes() throws IOException {
        Path script = repo("fixtures/inputs/level1-crash.txt");
        Path shipped = dir.resolve("shipped.mcap");
        Path fromFile = dir.resolve("from-file.mcap");
        Path levels = Files.createDirectory(dir.resolve("levels"));
        Path level = Files.copy(repo("game/src/main/resources/spacetow/levels/level1.json"), levels.resolve("level1.json"));
        CliRun a = run("record", "--level", "1", "--input", script.toString(), "-o", shipped.toString());
        CliRun b = run("record", "--level-file", level.toString(), "--input", script.toString(), "-o", fromFile.toString());
        assertEquals(ExitCode.OK, b.code(), b.err());
        assertEquals(a.out().replace(shipped.toString(), "OUT"), b.out().replace(fromFile.toString(), "OUT"),
                "the same level, the same run");
        assertEquals(ExitCode.OK, run("replay", fromFile.toString()).code());
        CliRun clash = run("record", "--level-file", level.toString(), "--input", script.toString(), "-o",
                level.toString(), "-f");
        assertEquals(ExitCode.BAD_INPUT, clash.code());
        assertTrue(clash.err().contains("is also an input"), clash.err());
    }

    @Test
    void theOldPresetNameDefaultStillWorksWithANotice() {
        Path old = dir.resolve("old.mcap");
        Path renamed = dir.resolve("balanced.mcap");
        String script = repo("fixtures/inputs/level1-crash.txt").toString();
        CliRun r = run("record", "--level", "1", "--input", script, "--out", old.toString(), "--preset", "default");
        assertEquals(ExitCode.OK, r.code(), r.err());
        assertEquals("spacetow: note: --preset default is deprecated and will be removed; use --preset balanced (the same"
                + " settings; they are not the engine's default configuration)", r.err().strip());
        CliRun b = run("record", "--level", "1", "--input", script, "--out", renamed.toString(), "--preset", "BALANCED");
        assertEquals(ExitCode.OK, b.code(), b.err());
        assertEquals("", b.err());
        assertEquals(r.out().substring(r.out().indexOf("final hash")).replace(old.toString(), ""),
                b.out().substring(b.out().indexOf("final hash")).replace(renamed.toString(), ""), "the same settings");
    }

    @Test
    void replayFromResumesAGameTraceAtTheNearestKeyframe() {
        Path out = dir.resolve("crash.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt").toString(), "--out",
                out.toString(), "--keyframe-every", "100");
        assertEquals(ExitCode.OK, r.code(), r.err());
        CliRun from = run("replay", out.toString(), "--from", "250");
        assertEquals(ExitCode.OK, from.code(), from.err());
        assertTrue(from.out().contains(": OK (level1, updates 250..452, resumed at keyframe 200 (252 updates simulated), "
                + "203 states compared, no divergence)"), from.out());
        CliRun seconds = run("replay", out.toString(), "--from", "5s");
        assertEquals(ExitCode.OK, seconds.code(), seconds.err());
        assertTrue(seconds.out().contains(": OK (level1, updates 250..452, resumed at keyframe 200"), "5 s at 50 Hz is"
                + " update 250: " + seconds.out());
    }

    @Test
    void divergenceExitsThreeNamingUpdateBodyFieldAndBits() throws IOException {
        Path bad = dir.resolve("bad.mcap");
        DivergentTraces.pendulum(bad, 30);
        CliRun r = run("replay", bad.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.out() + r.err());
        assertTrue(r.out().matches("(?s).*first divergence at update 1, body 1 \\(bob\\), field y: expected 0x[0-9a-f]{16} \\(.*\\), got 0x[0-9a-f]{16} \\(.*\\)\\R"),
                r.out());
    }

    @Test
    void verifyPrintsATableAndExitsThreeWhenAnyDiverged() throws IOException {
        Path good = sim("good.mcap", 20);
        Path bad = dir.resolve("bad.mcap");
        DivergentTraces.pendulum(bad, 20);
        CliRun r = run("verify", good.toString(), bad.toString());
        assertEquals(ExitCode.DIVERGED, r.code(), r.err());
        String[] lines = r.out().split("\\R");
        assertTrue(lines[0].matches("FILE +LEVEL +UPDATES +RESULT"), lines[0]);
        assertTrue(lines[1].endsWith("ok"), lines[1]);
        assertTrue(lines[2].contains("DIVERGED: first divergence at update 1"), lines[2]);
        assertEquals("1 of 2 traces ok", lines[3]);
        assertEquals("", r.err(), "no progress when not on a terminal");
        assertEquals(ExitCode.OK, run("verify", good.toString()).code());
        CliRun missing = run("verify", good.toString(), dir.resolve("missing.mcap").toString());
        assertEquals(ExitCode.BAD_INPUT, missing.code(), missing.out());
        assertTrue(missing.out().contains("UNREADABLE: " + dir.resolve("missing.mcap") + ": no such file"), missing.out());
    }

    @Test
    void badInputIsOneLineAndExitTwo() throws IOException {
        Path notMcap = dir.resolve("not.mcap");
        Files.writeString(notMcap, "hello");
        Path script = dir.resolve("bad.txt");
        Files.writeString(script, "10 none\n5 jump\n");
        Path out = dir.resolve("never.mcap");
        Path trace = sim("t.mcap", 10);
        String[][] cases = {
            {"replay", dir.resolve("missing.mcap").toString()},
            {"replay", notMcap.toString()},
            {"replay", trace.toString(), "--from", "11"},
            {"info", notMcap.toString()},
            {"record", "--level", "9", "--input", repo("fixtures/inputs/level1-crash.txt").toString(), "--out", out.toString()},
            {"record", "--level", "1", "--input", script.toString(), "--out", out.toString()},
            {"record", "--level", "1", "--input", dir.resolve("none.txt").toString(), "--out", out.toString()},
            {"sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "0", "--out", out.toString()},
            {"sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "5", "--out", out.toString(), "--config", "warp=9"},
            {"sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "5", "--out", out.toString(), "--config", "deltaT=-1"},
            {"sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "5", "--out", dir.resolve("no/such/dir.mcap").toString()},
            {"sim", script.toString(), "--updates", "5", "--out", out.toString()},
            // Ten times the pendulum's stiffness limit for this step: the connector blows up.
            {"sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "100", "--out", out.toString(),
                "--config", "iterations=1", "--config", "substeps=1", "--config", "deltaT=1"},
        };
        for (String[] args : cases) {
            CliRun r = run(args);
            String what = String.join(" ", args) + " -> " + r.err();
            assertEquals(ExitCode.BAD_INPUT, r.code(), what);
            assertTrue(r.err().startsWith("spacetow: "), what);
            assertEquals(1, r.err().strip().lines().count(), what);
            assertFalse(r.err().contains("Exception"), what);
            assertFalse(Files.exists(out), what);
        }
    }

    @Test
    void configOverridesAreRecordedAndReplayed() {
        Path out = dir.resolve("c.mcap");
        CliRun r = run("sim", repo("fixtures/scenes/pendulum.json").toString(), "--updates", "50", "--out", out.toString(),
                "--config", "iterations=20", "--config", "integrator=rk4", "--config", "gravityY=-1.5",
                "--state-every", "10", "--compression", "lz4");
        assertEquals(ExitCode.OK, r.code(), r.err());
        CliRun info = run("info", out.toString());
        assertTrue(info.out().contains("\"gravityY\":-1.5"), info.out());
        assertTrue(info.out().contains("\"iterations\":20,\"substeps\":2,\"integrator\":\"RK4\""), info.out());
        assertTrue(info.out().contains("states:      5 (every 10 updates)"), info.out());
        CliRun replay = run("replay", out.toString());
        assertEquals(ExitCode.OK, replay.code(), replay.out() + replay.err());
        assertTrue(replay.out().contains("5 states compared"), replay.out());
    }

    @Test
    void everyCommandHasHelp() {
        for (String command : new String[] {"record", "replay", "verify", "info", "sim"}) {
            CliRun r = run(command, "--help");
            assertEquals(ExitCode.OK, r.code(), command);
            assertTrue(r.out().startsWith("Usage: spacetow " + command), r.out());
        }
    }
}
