package spacetow.cli;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;

/** One in-process run of the CLI, as the command tests make it: exit code and everything printed. */
public record CliRun(int code, String out, String err) {
    /** Runs {@code spacetow args...} through {@link Main#run}, capturing both streams. */
    public static CliRun run(String... args) {
        StringWriter out = new StringWriter();
        StringWriter err = new StringWriter();
        int code = Main.run(new PrintWriter(out, true), new PrintWriter(err, true), args);
        return new CliRun(code, out.toString(), err.toString());
    }

    /** Runs {@code base} followed by {@code extra} and asserts it exits 0 (failing with its stderr). */
    public static CliRun runOk(String[] base, String... extra) {
        String[] args = new String[base.length + extra.length];
        System.arraycopy(base, 0, args, 0, base.length);
        System.arraycopy(extra, 0, args, base.length, extra.length);
        CliRun r = run(args);
        assertEquals(ExitCode.OK, r.code(), r.err());
        return r;
    }

    /** Runs {@code args} and asserts it is refused as bad input with exactly {@code message} and writes no {@code out}. */
    public static void assertRejected(Path out, String message, String... args) {
        CliRun r = run(args);
        String command = String.join(" ", args);
        assertEquals(ExitCode.BAD_INPUT, r.code(), command);
        assertEquals(message, r.err().strip(), command);
        assertFalse(Files.exists(out), command);
    }
}
