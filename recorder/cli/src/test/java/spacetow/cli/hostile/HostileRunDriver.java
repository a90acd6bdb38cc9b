package spacetow.cli.hostile;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.nio.file.Files;
import java.nio.file.Path;
import spacetow.cli.Main;

/**
 * Runs many command lines in one JVM (started with a small heap by {@link HostileCorpusTest}),
 * one per line of the file named by its argument, arguments separated by tabs. For each it prints
 * one line: exit code, milliseconds, the number of lines on stderr, the first of them, and what
 * went to stdout (lines joined by " | "). An
 * {@link OutOfMemoryError} ends the JVM, and with it the test.
 */
public final class HostileRunDriver {
    private HostileRunDriver() {
    }

    public static void main(String[] args) throws Exception {
        for (String line : Files.readAllLines(Path.of(args[0]))) {
            StringWriter out = new StringWriter();
            StringWriter err = new StringWriter();
            long start = System.nanoTime();
            int code = Main.run(new PrintWriter(out, true), new PrintWriter(err, true), line.split("\t"));
            long millis = (System.nanoTime() - start) / 1_000_000;
            String[] lines = err.toString().lines().toArray(String[]::new);
            String printed = String.join(" | ", out.toString().lines().toList());
            System.out.println(code + "\t" + millis + "\t" + lines.length + "\t" + (lines.length == 0 ? "" : lines[0]) + "\t"
                    + printed.substring(0, Math.min(2000, printed.length())));
        }
    }
}
