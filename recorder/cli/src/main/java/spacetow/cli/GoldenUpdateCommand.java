package spacetow.cli;

import java.io.IOException;
import java.io.PrintWriter;
import java.nio.file.FileSystemException;
import java.util.List;
import java.util.concurrent.Callable;
import picocli.CommandLine.Command;
import picocli.CommandLine.Model.CommandSpec;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Spec;
import spacetow.files.ExclusiveLock;
import spacetow.files.OutputRefusedException;
import spacetow.files.OutputWriteException;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenException;
import spacetow.golden.GoldenOrder;
import spacetow.golden.GoldenRepo;
import spacetow.golden.GoldenUpdater;
import spacetow.golden.GoldenVerifier;
import spacetow.trace.diff.DiffText;

/** {@code spacetow golden update}: re-records goldens on purpose, atomically, and says what changed. */
@Command(name = "update", mixinStandardHelpOptions = true,
        description = {"Re-record goldens at once, without review.",
                "Each selected golden is re-recorded from its manifest entry to a temporary file and renamed over",
                "the old one only when complete; unchanged goldens are left as they are; golden/ is locked meanwhile.",
                "A branch is re-recorded after its parent, and whenever its parent is selected.",
                "Prints what changed.",
                "golden verify + golden review is the usual way.",
                "Refused in CI. Exit 0 done, 2 refused."})
final class GoldenUpdateCommand implements Callable<Integer> {
    @Spec
    CommandSpec spec;

    @Option(names = "--only", paramLabel = "NAME", split = ",", description = "Only these goldens (e.g. level1-complete).")
    List<String> only;

    @Option(names = "--level", paramLabel = "N", description = "Only the goldens of level N.")
    Integer level;

    @Option(names = "--re-encode", description = "Also rewrite goldens whose run is unchanged but whose file the"
            + " manifest's recording options now write differently (compression, indexes); every message stays as it was.")
    boolean reencode;

    @Mixin
    GoldenContext golden;

    @Override
    public Integer call() throws IOException {
        GoldenRepo repo = golden.writable("golden update");
        // A branch is recorded from its parent's stored trace: after it, and again whenever it is.
        List<GoldenEntry> entries = GoldenOrder.withBranches(repo.manifest(),
                GoldenSelection.select(repo.manifest(), only, level, null));
        try (ExclusiveLock lock = lock(repo)) {
            return update(repo, entries);
        }
    }

    /** The lock on golden/ held for the whole update: a second update at once is refused, not interleaved. */
    static ExclusiveLock lock(GoldenRepo repo) {
        try {
            return repo.lock();
        } catch (OutputRefusedException e) {
            throw new UserInputException(e.getMessage(), e);
        } catch (IOException e) {
            throw Outputs.writeFailed(null, repo.goldenDir(), e);
        }
    }

    private int update(GoldenRepo repo, List<GoldenEntry> entries) throws IOException {
        GoldenUpdater updater = new GoldenUpdater(repo, reencode);
        PrintWriter out = spec.commandLine().getOut();
        int changed = 0;
        GoldenVerifier counter = new GoldenVerifier(repo);
        try (Progress progress = Progress.start(spec, "golden update", ParallelVerify.updates(counter, entries), "updates")) {
            long done = 0;
            for (GoldenEntry entry : entries) {
                changed += updateOne(repo, updater, entry, out);
                done += counter.updates(entry);
                progress.stepTo(done);
            }
        }
        for (String orphan : repo.orphans()) {
            out.println("note: golden/" + orphan + " is not in the manifest (golden verify fails until it is deleted"
                    + " or listed)");
        }
        out.println("golden update: " + changed + " of " + entries.size() + " changed or new; review with git diff"
                + " --stat golden/ and commit them with the change that caused them");
        out.flush();
        return ExitCode.OK;
    }

    /** Re-records one golden and prints what became of it; 1 when it changed or is new. */
    private static int updateOne(GoldenRepo repo, GoldenUpdater updater, GoldenEntry entry, PrintWriter out)
            throws IOException {
        GoldenUpdater.Outcome outcome;
        try {
            outcome = updater.update(entry);
        } catch (GoldenException e) {
            throw new UserInputException(e.getMessage(), e);
        } catch (OutputWriteException | FileSystemException e) {
            // The new recording goes beside the golden and replaces it only once complete.
            throw new UserInputException("golden update " + entry.name() + ": cannot write "
                    + repo.relative(repo.golden(entry)) + ": " + OutputWriteException.reason(e) + "; it is unchanged", e);
        }
        switch (outcome.change()) {
            case UNCHANGED -> out.println(entry.label() + ": unchanged");
            case REENCODED -> out.println(entry.label() + ": re-encoded, every message unchanged (" + outcome.before()
                    + " -> " + outcome.after() + " bytes)");
            case NEW -> out.println(entry.label() + ": new golden " + repo.relative(repo.golden(entry)));
            case CHANGED -> {
                out.println(entry.label() + ": CHANGED, golden replaced");
                DiffText.render(outcome.report()).lines().forEach(line -> out.println("  " + line));
            }
        }
        out.flush();
        return outcome.change() == GoldenUpdater.Change.UNCHANGED ? 0 : 1;
    }
}
