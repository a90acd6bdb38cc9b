package spacetow.cli;

import java.io.PrintStream;
import java.io.PrintWriter;
import java.util.Locale;
import me.tongfei.progressbar.ConsoleProgressBarConsumer;
import me.tongfei.progressbar.ProgressBar;
import me.tongfei.progressbar.ProgressBarBuilder;
import me.tongfei.progressbar.ProgressBarStyle;

/**
 * Progress of a long command on standard error: on a terminal a bar (done / total, rate, time
 * left); otherwise a plain line every {@value #PLAIN_EVERY_SECONDS} s, so a log shows the run is
 * alive without filling up; nothing with {@code --quiet}. Wall-clock time is read here only, to
 * pace the lines; the simulation never sees it.
 */
public final class Progress implements AutoCloseable {
    static final long PLAIN_EVERY_SECONDS = 10;

    private final String task;
    private final long total;
    private final String unit;
    private final ProgressBar bar;
    private final PrintWriter plain;
    private final long started = System.nanoTime();
    private long nextLine = started + PLAIN_EVERY_SECONDS * 1_000_000_000L;

    private Progress(String task, long total, String unit, ProgressBar bar, PrintWriter plain) {
        this.task = task;
        this.total = total;
        this.unit = unit;
        this.bar = bar;
        this.plain = plain;
    }

    /** Progress of {@code task} over {@code total} {@code unit}s, shown as the command's options and terminal say. */
    public static Progress start(picocli.CommandLine.Model.CommandSpec spec, String task, long total, String unit) {
        if (quiet(spec)) {
            return new Progress(task, total, unit, null, null);
        }
        if (Terminal.interactive()) {
            PrintStream err = System.err;
            ProgressBar bar = new ProgressBarBuilder().setTaskName(task).setInitialMax(total).setUnit(" " + unit, 1)
                    .showSpeed().setStyle(ProgressBarStyle.ASCII).setUpdateIntervalMillis(250)
                    .setConsumer(new ConsoleProgressBarConsumer(err)).clearDisplayOnFinish().build();
            return new Progress(task, total, unit, bar, null);
        }
        return new Progress(task, total, unit, null, spec.commandLine().getErr());
    }

    /**
     * As {@link #start}, but nothing when standard output is not a terminal: for commands whose
     * standard error must stay clean when piped (a table or report that scripts read).
     */
    public static Progress onTerminal(picocli.CommandLine.Model.CommandSpec spec, String task, long total, String unit) {
        return Terminal.interactive() ? start(spec, task, total, unit) : none();
    }

    /**
     * Where a command's own progress lines go (one per scene measured, say): standard error, or
     * nowhere with {@code --quiet}, which leaves only errors and the result a command prints.
     */
    public static PrintWriter lines(picocli.CommandLine.Model.CommandSpec spec) {
        return quiet(spec) ? new PrintWriter(java.io.Writer.nullWriter()) : spec.commandLine().getErr();
    }

    /** Whether {@code -q/--quiet} was given, before or after the command's name (the option is inherited). */
    static boolean quiet(picocli.CommandLine.Model.CommandSpec spec) {
        return spec.root().userObject() instanceof SpaceTowCommand c && c.quiet;
    }

    /** Progress that shows nothing. */
    public static Progress none() {
        return new Progress("", 0, "", null, null);
    }

    /** {@code done} of the total are done; safe to call from several threads. */
    public synchronized void stepTo(long done) {
        if (bar != null) {
            bar.stepTo(done);
        } else if (plain != null) {
            long now = System.nanoTime();
            if (now >= nextLine) {
                nextLine = now + PLAIN_EVERY_SECONDS * 1_000_000_000L;
                plain.println(line(done, (now - started) / 1e9));
                plain.flush();
            }
        }
    }

    /** The plain line: {@code replaying l1.mcap: 1200/5000 updates (24%), 310 updates/s, about 12 s left}. */
    String line(long done, double seconds) {
        double rate = seconds > 0 ? done / seconds : 0;
        String left = rate > 0 ? String.format(Locale.ROOT, ", about %.0f s left", (total - done) / rate) : "";
        return String.format(Locale.ROOT, "%s: %d/%d %s (%.0f%%), %.0f %s/s%s", task, done, total, unit,
                total > 0 ? 100.0 * done / total : 100.0, rate, unit, left);
    }

    @Override
    public synchronized void close() {
        if (bar != null) {
            bar.close();
        }
    }
}
