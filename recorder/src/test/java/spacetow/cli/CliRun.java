package spacetow.cli;

import java.io.PrintWriter;
import java.io.StringWriter;

/** One in-process run of the CLI, as the command tests make it: exit code and everything printed. */
public record CliRun(int code, String out, String err) {
    /** Runs {@code spacetow args...} through {@link Main#run}, capturing both streams. */
    public static CliRun run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(err, true), args);
        return new CliRun(code, out.toString(), err.toString());
    }
}
