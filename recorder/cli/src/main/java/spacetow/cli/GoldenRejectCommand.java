package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.Path;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;

/** {@code spacetow golden reject}: drops pending recordings, leaving the goldens as they are. */
@Command(name = "reject", mixinStandardHelpOptions = true,
        description = {"Delete the pending recordings of the named goldens (or --all); the stored goldens stay as they",
                "are. Every name is checked first, so a bad one changes nothing. Refused in CI.",
                "Exit 0 done, 2 bad name or refused."})
final class GoldenRejectCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "0..*", paramLabel = "NAME", description = "Pending goldens (names, golden/NAME.mcap or globs).")
    List<String> names;

    @Option(names = "--all", description = "Every pending golden.")
    boolean all;

    @Option(names = "--root", paramLabel = "DIR", description = "Repository root (default as for golden verify).")
    Path root;

    @Mixin
    CiOptions ci;

    @Override
    public Integer call() throws IOException {
        ci.refuse("golden reject");
        GoldenRepo repo = GoldenCommand.repo(root);
        GoldenPending pending = repo.pending();
        List<String> chosen = PendingSelection.resolve(pending, names, all, "golden reject", false, false);
        PrintWriter out = spec.commandLine().getOut();
        for (String name : chosen) {
            pending.reject(name);
            out.println("rejected " + name + ": golden/.pending/" + name + ".mcap deleted");
        }
        out.println("golden reject: " + chosen.size() + " rejected");
        out.flush();
        return ExitCode.OK;
    }
}
