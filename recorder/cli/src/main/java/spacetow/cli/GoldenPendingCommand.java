package spacetow.cli;

import java.io.PrintWriter;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Spec;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;

/** {@code spacetow golden pending}: lists the pending goldens, one line of story each. */
@Command(name = "pending", mixinStandardHelpOptions = true,
        description = {"List the pending goldens, with one line of story each.",
                "The story: how the runs end, how many events differ, the first divergence.",
                "Exit 0; 2 on a pending file that is not a valid trace."})
final class GoldenPendingCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Mixin
    GoldenContext golden;

    @Override
    public Integer call() {
        GoldenRepo repo = golden.repo();
        GoldenPending pending = repo.pending();
        PrintWriter out = spec.commandLine().getOut();
        List<String> names = PendingSelection.resolve(pending, null, true, "golden pending", true, false);
        if (names.isEmpty()) {
            out.println("no pending goldens");
            out.flush();
            return ExitCode.OK;
        }
        int width = names.stream().mapToInt(String::length).max().orElse(0);
        for (String name : names) {
            String story;
            try {
                story = pending.story(name);
            } catch (GoldenException e) {
                throw new UserInputException(e.getMessage(), e);
            }
            out.printf("%-" + width + "s  %s  %s%n", name, pending.isNew(name) ? "new    " : "changed", story);
        }
        out.println(names.size() + " pending: ./spacetow golden review, or golden accept|reject NAME...|--all");
        out.flush();
        return ExitCode.OK;
    }
}
