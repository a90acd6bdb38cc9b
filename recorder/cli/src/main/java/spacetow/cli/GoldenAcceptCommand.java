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

/** {@code spacetow golden accept}: makes pending recordings the goldens, each in one atomic rename. */
@Command(name = "accept", mixinStandardHelpOptions = true,
        description = {"Make the pending recordings of the named goldens (or --all) the stored goldens: each replaces",
                "golden/NAME.mcap in one atomic rename; an added golden also joins the manifest. Every name is",
                "checked first, so a bad one changes nothing. Refused in CI. Exit 0 done, 2 bad name or refused."})
final class GoldenAcceptCommand implements Callable<Integer> {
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
        ci.refuse("golden accept");
        GoldenRepo repo = GoldenCommand.repo(root);
        GoldenPending pending = repo.pending();
        List<String> chosen = PendingSelection.resolve(pending, names, all, "golden accept", false, true);
        PrintWriter out = spec.commandLine().getOut();
        for (String name : chosen) {
            boolean added = pending.isNew(name);
            pending.accept(name);
            out.println("accepted " + name + ": golden/" + name + ".mcap " + (added ? "added to the manifest" : "replaced"));
        }
        out.println("golden accept: " + chosen.size() + " accepted; commit golden/ with the change that caused them");
        out.flush();
        return ExitCode.OK;
    }
}
