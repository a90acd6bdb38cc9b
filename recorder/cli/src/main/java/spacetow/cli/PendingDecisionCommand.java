package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.FileSystemException;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputWriteException;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;

/**
 * {@code golden accept} and {@code golden reject}: one decision applied to the named pending
 * goldens (or {@code --all}), every name checked before the first is acted on, holding the lock
 * on golden/ throughout (so an accept never interleaves with an update or another accept).
 */
abstract class PendingDecisionCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "0..*", paramLabel = "NAME", description = "Pending goldens (names, golden/NAME.mcap or globs).")
    List<String> names;

    @Option(names = "--all", description = "Every pending golden.")
    boolean all;

    @Mixin
    GoldenContext golden;

    /** "golden accept". */
    abstract String command();

    /** Whether the pending trace must read before the decision (not to throw a damaged one away). */
    abstract boolean needsReadable();

    /** Applies the decision to one pending golden; returns the line to print. */
    abstract String decide(GoldenPending pending, String name) throws IOException;

    /** The order the decisions are applied in; as chosen unless a decision depends on another. */
    List<String> order(GoldenPending pending, List<String> chosen) {
        return chosen;
    }

    /** The closing line for {@code count} decisions. */
    abstract String done(int count);

    /**
     * {@link #decide}, with a failure to write (a full disk) as one line: each decision is applied
     * whole or not at all, so the golden and its pending recording are as they were.
     */
    private String decideOrSay(GoldenPending pending, String name) throws IOException {
        try {
            return decide(pending, name);
        } catch (OutputWriteException | FileSystemException e) {
            throw new UserInputException(command() + " " + name + ": cannot write golden/: " + OutputWriteException.reason(e)
                    + "; its golden is unchanged and it is still pending", e);
        }
    }

    @Override
    public Integer call() throws IOException {
        GoldenRepo repo = golden.writable(command());
        try (ExclusiveLock lock = GoldenUpdateCommand.lock(repo)) {
            GoldenPending pending = repo.pending();
            List<String> chosen = order(pending,
                    PendingSelection.resolve(pending, names, all, command(), false, needsReadable()));
            PrintWriter out = spec.commandLine().getOut();
            for (String name : chosen) {
                out.println(decideOrSay(pending, name));
            }
            out.println(command() + ": " + done(chosen.size()));
            out.flush();
            return ExitCode.OK;
        }
    }
}
