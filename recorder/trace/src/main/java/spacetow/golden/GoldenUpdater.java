package spacetow.golden;

import java.io.IOException;
import java.nio.file.DirectoryStream;
import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.StandardCopyOption;
import java.util.Map;
import spacetow.mcap.McapFormatException;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/**
 * Re-records goldens, on purpose only. Each entry is recorded to {@code golden/NAME.mcap.new}
 * (itself written as a unique {@code .partial} file and renamed), diffed against the current golden, and
 * only then renamed over it in one atomic move: however the update is interrupted, every golden
 * is either the old file or the complete new one, never half written. A golden whose behaviour
 * did not change is left untouched (its bytes would only differ in the environment record).
 * Refused in CI ({@link Ci}), so a CI run can never bless a change.
 */
public final class GoldenUpdater {
    /** Suffix of the complete new recording waiting to replace a golden. */
    static final String NEW_SUFFIX = ".new";

    private final GoldenRepo repo;
    /** Runs just before a golden is replaced (tests interrupt the update there). */
    private final Runnable beforeReplace;
    /** Also replace a golden whose run is unchanged but whose file the manifest's recording options now write differently. */
    private final boolean reencode;

    public GoldenUpdater(GoldenRepo repo) {
        this(repo, false);
    }

    /** With {@code reencode}, a golden that behaves the same is still rewritten when its bytes would change. */
    public GoldenUpdater(GoldenRepo repo, boolean reencode) {
        this(repo, () -> {
        }, reencode);
    }

    GoldenUpdater(GoldenRepo repo, Runnable beforeReplace) {
        this(repo, beforeReplace, false);
    }

    private GoldenUpdater(GoldenRepo repo, Runnable beforeReplace, boolean reencode) {
        this.repo = repo;
        this.beforeReplace = beforeReplace;
        this.reencode = reencode;
    }

    /** What an update did to one golden. */
    public enum Change {
        /** There was no golden (or an unreadable one); now there is. */
        NEW,
        /** The fresh run behaves the same; the golden was kept as it was. */
        UNCHANGED,
        /**
         * The fresh run behaves the same (every message equal, every double by its bits) but is
         * written differently (the manifest's recording options changed); the golden was replaced.
         */
        REENCODED,
        /** The fresh run differs; the golden was replaced. */
        CHANGED
    }

    /**
     * The outcome for one entry.
     *
     * @param report the diff of the old golden against the new one (null for NEW)
     * @param before the old golden's size in bytes (0 for NEW)
     * @param after the new recording's size in bytes
     */
    public record Outcome(GoldenEntry entry, Change change, DiffReport report, long before, long after) {
    }

    /** Throws when {@code environment} says CI ({@link Ci#on(Map)}): goldens are never updated by CI. */
    public static void refuseUnderCi(Map<String, String> environment) {
        refuseUnderCi(null, environment, "golden update");
    }

    /** Throws when CI is on (the override, else the environment): {@code what} would write to golden/. */
    public static void refuseUnderCi(Boolean override, Map<String, String> environment, String what) {
        if (Ci.on(override, environment)) {
            throw new GoldenException(what + " refused: " + Ci.why(override, environment)
                    + "; goldens change only on purpose, on a developer machine, after reviewing the diff");
        }
    }

    public Outcome update(GoldenEntry entry) throws IOException {
        Path golden = repo.golden(entry);
        Path fresh = golden.resolveSibling(entry.trace() + NEW_SUFFIX);
        Files.deleteIfExists(fresh);
        deleteLeftovers(fresh);
        GoldenRecording.of(repo, entry).record(repo, fresh);
        try {
            long before = Files.exists(golden) ? Files.size(golden) : 0;
            long after = Files.size(fresh);
            Trace next = TraceReader.read(fresh);
            Trace old = readable(golden);
            DiffReport report = old == null ? null
                    : TraceDiff.compare(old, next, Tolerance.exact(), repo.relative(golden),
                            repo.relative(golden) + " (re-recorded)");
            boolean same = report != null && report.same();
            if (same && !(reencode && Files.mismatch(fresh, golden) >= 0)) {
                Files.delete(fresh);
                return new Outcome(entry, Change.UNCHANGED, report, before, after);
            }
            beforeReplace.run();
            Files.move(fresh, golden, StandardCopyOption.REPLACE_EXISTING, StandardCopyOption.ATOMIC_MOVE);
            return new Outcome(entry, same ? Change.REENCODED : old == null ? Change.NEW : Change.CHANGED, report,
                    before, after);
        } finally {
            Files.deleteIfExists(fresh);
        }
    }

    /**
     * Removes the partial files an interrupted update of this golden left; callers hold the lock
     * on golden/ ({@link GoldenRepo#lock()}), so no live update is writing them.
     */
    private static void deleteLeftovers(Path fresh) throws IOException {
        try (DirectoryStream<Path> partials = Files.newDirectoryStream(fresh.getParent(),
                fresh.getFileName() + ".*.partial")) {
            for (Path partial : partials) {
                Files.deleteIfExists(partial);
            }
        }
    }

    /** The golden, or null when there is none or it cannot be read (it is then simply replaced). */
    private static Trace readable(Path golden) throws IOException {
        if (!Files.exists(golden)) {
            return null;
        }
        try {
            return TraceReader.read(golden);
        } catch (McapFormatException | TraceFormatException e) {
            return null;
        }
    }
}
