package spacetow.cli;

import java.io.BufferedReader;
import java.io.PrintWriter;
import java.io.StringReader;
import java.io.StringWriter;
import java.util.Map;
import picocli.CommandLine;

/**
 * Runs the golden commands in-process with a chosen environment (so a test does not depend on
 * whether CI is set around it) and, for {@code golden review}, typed answers.
 */
record GoldenCli(int code, String out, String err) {
    static GoldenCli run(Map<String, String> environment, String... args) {
        return answering(environment, null, args);
    }

    static GoldenCli run(String... args) {
        return answering(Map.of(), null, args);
    }

    /** {@code answers}: the lines typed at review's prompt, or null. */
    static GoldenCli answering(Map<String, String> environment, String answers, String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        CommandLine line = Main.newCommandLine();
        line.setOut(new PrintWriter(out, true));
        line.setErr(new PrintWriter(err, true));
        for (CommandLine sub : line.getSubcommands().get("golden").getSubcommands().values()) {
            if (sub.getMixins().get("golden") instanceof GoldenContext golden) {
                golden.environment = environment;
            }
            if (answers != null && sub.getCommand() instanceof GoldenReviewCommand review) {
                review.input = new BufferedReader(new StringReader(answers));
            }
        }
        int code = line.execute(args);
        return new GoldenCli(code, out.toString(), err.toString());
    }
}
