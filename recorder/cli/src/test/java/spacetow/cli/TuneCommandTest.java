package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static spacetow.cli.CliRun.run;

import crappy.world.WorldConfig;
import java.io.IOException;
import java.nio.file.Path;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.TraceReader;

/** {@code tune} prints its choice with cost and errors; {@code sim --tuned} records at the setting it chooses. */
class TuneCommandTest {
    private static final Pattern CHOSEN = Pattern.compile(
            "(?m)^chosen (sie|heun|rk4)/(\\d+)/(\\d+)/(\\d+)/(\\d+)/(next|this): \\d+\\.\\d\\d us per update, position error"
                    + " \\d\\.\\d{3}e[-+]\\d+, energy error \\d\\.\\d{3}e[-+]\\d+$");

    @TempDir
    Path dir;

    private static String repo(String relative) {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve(relative).toString();
    }

    @Test
    void tunePrintsTheSceneTheReferenceAndTheChoice() {
        CliRun tune = run("tune", repo("fixtures/scenes/tune-stack.json"), "--updates", "60", "--rounds", "1");
        assertEquals(ExitCode.OK, tune.code(), tune.out() + tune.err());
        assertTrue(tune.out().startsWith("scene tune-stack.json: accuracy position <= 0.001 over 60 updates; reference"
                + " rk4/400/4/12/6/this; "), tune.out());
        assertTrue(CHOSEN.matcher(tune.out()).find(), tune.out());
    }

    @Test
    void simTunedRecordsTheChosenSolverSettings() throws IOException {
        Path out = dir.resolve("tuned.mcap");
        CliRun sim = run("sim", repo("fixtures/scenes/tune-spring.json"), "--updates", "60", "--tuned", "--out",
                out.toString());
        assertEquals(ExitCode.OK, sim.code(), sim.out() + sim.err());
        Matcher m = Pattern.compile("sim: tuned setting (\\w+)/(\\d+)/(\\d+)/(\\d+)/(\\d+)/(\\w+):").matcher(sim.err());
        assertTrue(m.find(), sim.err());
        WorldConfig config = TraceReader.read(out).run().config();
        assertEquals(Integer.parseInt(m.group(2)), config.iterations());
        assertEquals(Integer.parseInt(m.group(3)), config.substeps());
        assertEquals(Integer.parseInt(m.group(4)), config.contacts().velocityPasses());
        assertEquals(Integer.parseInt(m.group(5)), config.contacts().positionPasses());
    }

    @Test
    void tunedAndAPresetTogetherAreRefused() {
        CliRun sim = run("sim", repo("fixtures/scenes/tune-spring.json"), "--updates", "10", "--tuned", "--preset", "fast",
                "--out", dir.resolve("x.mcap").toString());
        assertEquals(ExitCode.BAD_INPUT, sim.code());
        assertEquals("spacetow: --tuned and --preset both choose the solver settings, expected one of them\n", sim.err());
    }
}
