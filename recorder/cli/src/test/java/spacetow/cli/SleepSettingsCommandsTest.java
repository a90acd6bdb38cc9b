package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import crappy.dynamics.SleepSettings;
import crappy.world.Preset;
import java.io.IOException;
import java.nio.file.Path;
import java.util.Map;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/** The sleep settings on the command line: chosen with --config or a scene file, kept in the trace, replayed from it. */
class SleepSettingsCommandsTest {
    private static final SleepSettings STACK_SLEEP = new SleepSettings(true, 0.01, 0.035, 0.5);

    @TempDir
    Path dir;

    private static String repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toString();
    }

    private Path sim(String scene, String name, String... extra) {
        Path out = dir.resolve(name);
        String[] base = {"sim", repo("fixtures/scenes/" + scene), "--updates", "150", "--out", out.toString(),
            "--keyframe-every", "40"};
        CliRun.runOk(base, extra);
        return out;
    }

    @Test
    void aSceneWithSleepingOnVerifiesAndResumesFromAKeyframeWithBodiesAsleep() throws IOException {
        Path trace = sim("sleeping-stack.json", "stack.mcap");
        assertEquals(STACK_SLEEP, TraceReader.read(trace).run().config().sleep());
        CliRun verify = run("verify", trace.toString());
        assertEquals(ExitCode.OK, verify.code(), verify.out() + verify.err());
        assertTrue(verify.out().contains("1 of 1 traces ok"), verify.out());
        CliRun from = run("replay", trace.toString(), "--from", "90");
        assertEquals(ExitCode.OK, from.code(), from.out() + from.err());
        assertTrue(from.out().contains("resumed at keyframe 80"), from.out());
        CliRun info = run("info", trace.toString());
        assertTrue(info.out().contains("\"sleep\":true,\"sleepLinearTolerance\":0.01,"), info.out());
    }

    @Test
    void configEntriesOverrideTheScenesSleepSettingsAndReachTheEngine() throws IOException {
        Path off = sim("sleeping-stack.json", "off.mcap", "--config", "sleep=false");
        Path tuned = sim("sleeping-stack.json", "tuned.mcap", "--config", "sleepLinearTolerance=0.05",
                "--config", "sleepAngularTolerance=0.1", "--config", "timeToSleep=1.25");
        assertEquals(STACK_SLEEP.withEnabled(false), TraceReader.read(off).run().config().sleep());
        assertEquals(new SleepSettings(true, 0.05, 0.1, 1.25), TraceReader.read(tuned).run().config().sleep());
        Trace on = TraceReader.read(sim("sleeping-stack.json", "on.mcap"));
        assertNotEquals(on.states().lastEntry().getValue().hash(),
                TraceReader.read(off).states().lastEntry().getValue().hash(), "sleeping changes the run");
        for (Path p : new Path[] {off, tuned}) {
            CliRun verify = run("verify", p.toString());
            assertEquals(ExitCode.OK, verify.code(), p + ": " + verify.out() + verify.err());
        }
    }

    @Test
    void aSceneWithoutSleepTakesItFromTheConfig() throws IOException {
        Path trace = sim("pendulum.json", "pendulum.mcap", "--config", "sleep=true");
        assertEquals(SleepSettings.ON, TraceReader.read(trace).run().config().sleep());
        assertEquals(ExitCode.OK, run("replay", trace.toString(), "--from", "130").code());
    }

    @Test
    void aLevelRecordedWithSleepingOnVerifies() throws IOException {
        Path out = dir.resolve("level1.mcap");
        CliRun r = run("record", "--level", "1", "--input", repo("fixtures/inputs/level1-crash.txt"), "--out",
                out.toString(), "--keyframe-every", "100", "--preset", "fast", "--config", "sleep=true");
        assertEquals(ExitCode.OK, r.code(), r.err());
        Trace trace = TraceReader.read(out);
        assertEquals(SleepSettings.ON, trace.run().config().sleep(), "--preset keeps the sleep settings");
        assertEquals(Preset.FAST.iterations(), trace.run().config().iterations());
        assertTrue(trace.keyframes().values().stream().anyMatch(k -> k.toString().contains("\"asleep\":true")),
                "the crash debris comes to rest and sleeps");
        CliRun verify = run("verify", out.toString());
        assertEquals(ExitCode.OK, verify.code(), verify.out() + verify.err());
        CliRun from = run("replay", out.toString(), "--from", "250");
        assertEquals(ExitCode.OK, from.code(), from.out() + from.err());
    }

    @Test
    void aPresetLeavesTheSleepKeysAlone() {
        RecordingOptionsMixin options = new RecordingOptionsMixin();
        options.preset = "accurate";
        options.config.put("sleep", "true");
        Map<String, String> overrides = options.configOverrides();
        assertEquals("true", overrides.get("sleep"));
        assertFalse(overrides.containsKey("timeToSleep") || overrides.containsKey("sleepLinearTolerance"), overrides.toString());
    }

    @Test
    void badSleepValuesAreOneLineNamingKeyValueAndExpectation() {
        Path out = dir.resolve("never.mcap");
        String[][] cases = {
            {"sleep=maybe", "spacetow: --config sleep=maybe: sleep must be true or false but was 'maybe'"},
            {"sleep=on", "spacetow: --config sleep=on: sleep must be true or false but was 'on'"},
            {"sleep=TRUE", "spacetow: --config sleep=TRUE: sleep must be true or false but was 'TRUE'"},
            {"sleepLinearTolerance=-0.5", "spacetow: --config sleepLinearTolerance=-0.5: sleep linearTolerance must be"
                    + " >= 0 and finite but was -0.5"},
            {"sleepAngularTolerance=fast", "spacetow: --config sleepAngularTolerance=fast: sleepAngularTolerance must be"
                    + " a number but was 'fast'"},
            {"timeToSleep=0", "spacetow: --config timeToSleep=0: sleep timeToSleep must be > 0 and finite but was 0.0"},
            {"timeToSleep=Infinity", "spacetow: --config timeToSleep=Infinity: sleep timeToSleep must be > 0 and finite"
                    + " but was Infinity"},
        };
        for (String[] c : cases) {
            CliRun.assertRejected(out, c[1], "sim", repo("fixtures/scenes/pendulum.json"), "--updates", "5", "--out",
                    out.toString(), "--config", c[0]);
        }
    }
}
