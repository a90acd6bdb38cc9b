package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.PrintWriter;
import java.io.StringWriter;
import org.junit.jupiter.api.Test;
import picocli.CommandLine;

/** Progress off a terminal: a plain line with done / total, rate and time left; nothing with --quiet. */
class ProgressTest {
    @Test
    void thePlainLineSaysDoneTotalRateAndTimeLeft() {
        CommandLine line = Main.newCommandLine();
        line.setErr(new PrintWriter(new StringWriter()));
        Progress progress = Progress.start(line.getSubcommands().get("replay").getCommandSpec(), "replaying l1.mcap",
                5000, "updates");
        assertEquals("replaying l1.mcap: 1200/5000 updates (24%), 300 updates/s, about 13 s left",
                progress.line(1200, 4.0));
        assertEquals("replaying l1.mcap: 0/5000 updates (0%), 0 updates/s", progress.line(0, 0.0));
    }

    @Test
    void quietCanBeGivenAfterTheCommandToo() {
        CommandLine line = Main.newCommandLine();
        line.parseArgs("replay", "x.mcap", "--quiet");
        assertEquals(true, ((SpaceTowCommand) line.getCommandSpec().userObject()).quiet);
    }

    @Test
    void quietShowsNothingAndAShortRunNoLine() {
        StringWriter err = new StringWriter();
        CommandLine line = Main.newCommandLine();
        line.setErr(new PrintWriter(err, true));
        line.parseArgs("--quiet", "replay", "x.mcap");
        try (Progress quiet = Progress.start(line.getSubcommands().get("replay").getCommandSpec(), "replaying", 10,
                "updates")) {
            quiet.stepTo(10);
        }
        try (Progress shortRun = Progress.start(line.getCommandSpec(), "replaying", 10, "updates")) {
            shortRun.stepTo(10);
        }
        assertEquals("", err.toString(), "a run shorter than " + Progress.PLAIN_EVERY_SECONDS + " s prints nothing");
    }
}
