package spacetow.cli;

import java.io.BufferedReader;
import java.io.IOException;
import java.io.InputStreamReader;
import java.io.PrintWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Locale;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Parameters;
import picocli.CommandLine.Spec;
import spacetow.files.ExclusiveLock;
import spacetow.golden.GoldenAcceptance;
import spacetow.golden.GoldenPending;
import spacetow.golden.GoldenRepo;
import spacetow.trace.diff.DiffHtml;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.RunOutcome;

/**
 * {@code spacetow golden review}: walks the pending goldens on a terminal, as {@code cargo insta
 * review} does: the story and the first divergence of each, where its HTML report with the error
 * plots is, then accept, reject or skip. Accepting follows {@code golden accept}'s rules for
 * branches ({@link GoldenAcceptance}): parents are reviewed first, a branch of a parent accepted in
 * the walk is recorded again from it before it is shown, and the other branches of an accepted
 * parent (those the walk does not come to) are verified again.
 */
@Command(name = "review", mixinStandardHelpOptions = true,
        description = {"Walk the pending goldens on a terminal: accept, reject or skip each.",
                "For each: the story (how the runs end, the events, the first divergence), where its HTML report",
                "and plots are, then [a]ccept, [r]eject, [s]kip or [q]uit. Parents come before their branches, as",
                "in golden accept: a branch of a parent accepted here is recorded again from it before it is shown,",
                "and any other branch of it is verified again and left pending if it differs. Without a terminal",
                "use golden accept|reject. Refused in CI. Exit 0 when reviewed, 2 on bad input."})
final class GoldenReviewCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Parameters(arity = "0..*", paramLabel = "NAME", description = "Pending goldens to review (default: all).")
    List<String> names;

    @Mixin
    GoldenContext golden;

    /** The answers; tests set it, otherwise the terminal's input. */
    BufferedReader input;

    @Override
    public Integer call() throws IOException {
        GoldenRepo repo = golden.writable("golden review");
        try (ExclusiveLock lock = GoldenUpdateCommand.lock(repo)) {
            return review(repo);
        }
    }

    /** The walk, holding the lock on golden/ (an accept never interleaves with an update). */
    private int review(GoldenRepo repo) throws IOException {
        GoldenPending pending = repo.pending();
        List<String> chosen = PendingSelection.resolve(pending, names, false, "golden review", true, true);
        PrintWriter out = spec.commandLine().getOut();
        if (chosen.isEmpty()) {
            out.println("no pending goldens");
            out.flush();
            return ExitCode.OK;
        }
        BufferedReader answers = answers();
        GoldenAcceptance acceptance = GoldenAcceptance.of(repo, chosen);
        List<String> order = acceptance.order();
        int accepted = 0;
        int rejected = 0;
        for (int i = 0; i < order.size(); i++) {
            String name = order.get(i);
            out.println("=== " + (i + 1) + "/" + order.size() + " " + name + (pending.isNew(name) ? " (new golden)" : ""));
            String recordedAgain = acceptance.prepare(name);
            if (!recordedAgain.isEmpty()) {
                out.println(recordedAgain);
            }
            show(out, repo, pending, name);
            String answer = ask(out, answers);
            if (answer.equals("a")) {
                out.println(acceptance.accept(name));
                accepted++;
            } else if (answer.equals("r")) {
                pending.reject(name);
                acceptance.passed(name);
                rejected++;
                out.println("rejected: golden/.pending/" + name + ".mcap deleted");
            } else if (answer.equals("q")) {
                break;
            } else {
                acceptance.passed(name);
                out.println("skipped: still pending");
            }
        }
        acceptance.finish().forEach(out::println);
        out.println("golden review: " + accepted + " accepted, " + rejected + " rejected, "
                + pending.names().size() + " still pending");
        out.flush();
        return ExitCode.OK;
    }

    private void show(PrintWriter out, GoldenRepo repo, GoldenPending pending, String name) throws IOException {
        DiffReport report = pending.diff(name);
        if (report == null) {
            out.println("new golden: " + RunOutcome.of(pending.read(name)).describe());
            out.println("trace:  " + repo.relative(pending.trace(name)) + " (./spacetow info " + repo.relative(
                    pending.trace(name)) + ")");
            return;
        }
        out.print(DiffText.render(report));
        Path dir = repo.root().resolve("target").resolve("golden-review").resolve(name);
        Path index = HtmlReport.write(null, dir, "golden review " + name, DiffHtml.section(report, "golden-" + name));
        out.println("plots:  " + repo.relative(index) + " (HTML: event timeline, first divergence, error plot)");
    }

    /** One of a, r, s, q; end of input quits. */
    private static String ask(PrintWriter out, BufferedReader answers) throws IOException {
        while (true) {
            out.print("[a]ccept, [r]eject, [s]kip, [q]uit? ");
            out.flush();
            String line = answers.readLine();
            if (line == null) {
                out.println();
                return "q";
            }
            String a = line.trim().toLowerCase(Locale.ROOT);
            if (List.of("a", "r", "s", "q").contains(a)) {
                return a;
            }
            out.println("answer a, r, s or q");
        }
    }

    private BufferedReader answers() {
        if (input != null) {
            return input;
        }
        if (!Terminal.interactive()) {
            throw new UserInputException("golden review needs a terminal; without one use golden accept NAME...|--all"
                    + " or golden reject NAME...|--all (golden pending lists them)");
        }
        return new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
    }
}
