package spacetow.golden;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.LongConsumer;
import spacetow.mcap.McapFormatException;
import spacetow.mcap.ReadOptions;
import spacetow.trace.DoubleBits;
import spacetow.trace.Parent;
import spacetow.trace.ReplayResult;
import spacetow.trace.Replayer;
import spacetow.trace.TraceStream;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.DiffOptions;
import spacetow.trace.diff.TraceDiff;

/**
 * Verifies goldens against what the code records today. Fast path: when the golden was recorded
 * from exactly today's run (same level text, script, configuration, seed and recording options),
 * a replay of its inputs that matches every state hash, event and keyframe proves the fresh run
 * identical. Otherwise — a different run, or any divergence — the entry is recorded afresh and
 * diffed against the golden in exact mode, so the failure names the first divergent update, body
 * and field, with the growth of the error after it.
 *
 * <p>Where the fresh recording goes: outside CI it becomes a pending golden
 * ({@code golden/.pending/NAME.mcap}, {@link GoldenPending}) for {@code golden review} or
 * {@code golden accept}, and a missing golden is recorded there as a new one; in CI nothing is
 * written to {@code golden/}, the fresh trace goes to {@code target/golden-actual/}. A golden that
 * verifies clears its stale pending recording (outside CI). Safe to run for several entries at
 * once: each writes only its own files.
 */
public final class GoldenVerifier {
    private final GoldenRepo repo;
    private final boolean writePending;

    /** A verifier that never writes to golden/ (as in CI). */
    public GoldenVerifier(GoldenRepo repo) {
        this(repo, false);
    }

    /** {@code writePending}: record fresh runs that differ (or are new) as pending goldens. */
    public GoldenVerifier(GoldenRepo repo, boolean writePending) {
        this.repo = repo;
        this.writePending = writePending;
    }

    /** Checks that the entry can be recorded (its script reads, its level exists); a {@link GoldenException} if not. */
    public void check(GoldenEntry entry) {
        GoldenRecording.of(repo, entry);
    }

    /** Where a fresh recording of {@code entry} that differs is left. */
    public Path freshTrace(GoldenEntry entry) {
        return writePending ? repo.pending().trace(entry.name()) : repo.actual(entry);
    }

    public GoldenResult verify(GoldenEntry entry) {
        return verify(entry, update -> {
        });
    }

    /**
     * The last update of {@code entry}'s trace (its script's length, after its parent's update for
     * a branch), for progress displays; 0 when it cannot be read.
     */
    public long updates(GoldenEntry entry) {
        try {
            return GoldenRecording.of(repo, entry).lastUpdate();
        } catch (GoldenException e) {
            return 0;
        }
    }

    /** Verifies one entry; {@code progress} hears the update reached now and then (display only). */
    public GoldenResult verify(GoldenEntry entry, LongConsumer progress) {
        long start = System.nanoTime();
        Path golden = repo.golden(entry);
        try {
            if (!Files.exists(golden)) {
                return missing(entry, start);
            }
            GoldenRecording today = GoldenRecording.of(repo, entry);
            long updates;
            String parentChange;
            // Both the replay and the diff walk the traces one chunk at a time: memory does not grow with them.
            try (TraceStream expected = TraceReader.stream(golden, ReadOptions.defaults())) {
                if (sameRun(expected, today)) {
                    ReplayResult replay = Replayer.walking(expected).replay(expected.firstUpdate(), progress);
                    if (replay.matches() && expected.updates() == today.lastUpdate()) {
                        Files.deleteIfExists(repo.actual(entry));
                        if (writePending) {
                            repo.pending().clear(entry.name());
                        }
                        return new GoldenResult(entry, GoldenResult.Status.OK, expected.updates(), "ok", "", null,
                                millis(start), null);
                    }
                }
                updates = expected.finish();
                parentChange = parentChange(entry, expected.run().parent(), today);
            }
            Path actualFile = freshTrace(entry);
            today.record(repo, actualFile);
            DiffReport report;
            try (TraceStream expected = TraceReader.stream(golden, ReadOptions.defaults());
                    TraceStream actual = TraceReader.stream(actualFile, ReadOptions.defaults())) {
                report = TraceDiff.compare(expected, actual, DiffOptions.strictExact(), repo.relative(golden),
                        repo.relative(actualFile));
            }
            if (parentChange != null) {
                return failure(entry, GoldenResult.Status.DIVERGED, updates, parentChange + "; "
                        + (report.same() ? "the fresh recording matches otherwise" : oneLine(report)),
                        entry.label() + ": " + parentChange + "\n" + DiffText.render(report) + commands(entry, true),
                        report, start);
            }
            if (report.same()) {
                // Only the replay saw a difference (it also checks keyframes of scenes resumed
                // from); keep the fresh trace and say so rather than pass.
                return failure(entry, GoldenResult.Status.DIVERGED, updates,
                        "replay diverged but the fresh recording matches", "the replay of " + repo.relative(golden)
                                + " diverged, but a fresh recording diffs the same.\n" + commands(entry, true),
                        report, start);
            }
            return failure(entry, GoldenResult.Status.DIVERGED, updates, oneLine(report),
                    entry.label() + ": the fresh run differs from the golden\n" + DiffText.render(report)
                            + commands(entry, true), report, start);
        } catch (GoldenException e) {
            return failure(entry, GoldenResult.Status.BROKEN, 0, e.getMessage(), e.getMessage() + "\n", null, start);
        } catch (TraceStream.ReadFailure e) {
            return unreadable(entry, golden, (Exception) e.getCause(), start);
        } catch (IOException | TraceFormatException | spacetow.input.FormatException e) {
            return unreadable(entry, golden, e, start);
        }
    }

    /** A trace that could not be read ({@code e}: a malformed file, or the reason it could not be read or written). */
    private GoldenResult unreadable(GoldenEntry entry, Path golden, Exception e, long start) {
        if (e instanceof McapFormatException || e instanceof TraceFormatException
                || e instanceof spacetow.input.FormatException) {
            String message = repo.relative(golden) + " is not a readable trace: " + e.getMessage();
            return failure(entry, GoldenResult.Status.BROKEN, 0, message, message + "\n" + commands(entry, false), null,
                    start);
        }
        String message = "cannot read or write a trace of " + entry.label() + ": " + e.getMessage();
        return failure(entry, GoldenResult.Status.BROKEN, 0, message, message + "\n", null, start);
    }

    /** No golden: outside CI it is recorded as a pending new golden; either way the entry fails. */
    private GoldenResult missing(GoldenEntry entry, long start) throws IOException {
        String golden = repo.relative(repo.golden(entry));
        if (!writePending) {
            return failure(entry, GoldenResult.Status.MISSING, 0, "golden " + golden + " is missing",
                    "golden " + golden + " is listed in the manifest but missing.\n" + commands(entry, false), null,
                    start);
        }
        GoldenRecording today = GoldenRecording.of(repo, entry);
        Path fresh = freshTrace(entry);
        today.record(repo, fresh);
        return failure(entry, GoldenResult.Status.NEW, today.lastUpdate(), "new golden, pending review as "
                + repo.relative(fresh), entry.label() + ": " + golden + " does not exist yet; recorded as pending "
                + repo.relative(fresh) + "\n" + commands(entry, false), null, start);
    }

    /**
     * For a branch whose parent's run is no longer the one it was recorded from (the parent's state
     * at the branch's update differs), one line saying so; else null. A parent only re-encoded
     * keeps its run, so its branches are unaffected.
     */
    private String parentChange(GoldenEntry entry, Parent recorded, GoldenRecording today) throws IOException {
        Parent now = today.run().parent();
        if (!entry.isBranch() || recorded == null || now == null || recorded.start().equals(now.start())) {
            return null;
        }
        String parent = repo.relative(repo.goldenDir().resolve(entry.branch().parent() + ".mcap"));
        if (recorded.update() != now.update()) {
            return "its parent update changed: the branch was recorded from update " + recorded.update() + " of "
                    + recorded.file() + ", the manifest now says update " + now.update() + " of " + parent;
        }
        if (recorded.stateHash() == 0) {
            return "it was recorded before branches named their parent's state hash, so its start cannot be"
                    + " checked; re-record it (golden update --only " + entry.name() + ")";
        }
        return "its parent changed: the state hash of " + parent + " at update " + now.update() + " is now "
                + DoubleBits.hex64(now.stateHash()) + ", the branch was recorded from "
                + DoubleBits.hex64(recorded.stateHash());
    }

    /**
     * Whether the golden was recorded from the run the entry describes today, as far as its
     * metadata tells (that it lasts as long is known once it has been walked).
     */
    private boolean sameRun(TraceStream golden, GoldenRecording today) throws IOException {
        return golden.run().sameRunAs(today.run())
                && golden.stateEvery() == repo.manifest().recording().stateEvery()
                && golden.keyframeEvery() == repo.manifest().recording().keyframeEvery();
    }

    /** The story in one line: "completed at update 1889 -> crashed ... ; first divergence: update 176 ...". */
    static String oneLine(DiffReport report) {
        return DiffText.summary(report);
    }

    private String commands(GoldenEntry entry, boolean withActual) {
        StringBuilder sb = new StringBuilder();
        sb.append("reproduce: ./spacetow golden verify --only ").append(entry.name()).append('\n');
        if (withActual) {
            sb.append("inspect:   ./spacetow diff ").append(repo.relative(repo.golden(entry))).append(' ')
                    .append(repo.relative(freshTrace(entry))).append(" --html target/").append(entry.name())
                    .append("-diff\n");
        }
        if (writePending) {
            sb.append("review:    ./spacetow golden review ").append(entry.name()).append('\n');
            sb.append("accept (only if the change is intended): ./spacetow golden accept ").append(entry.name())
                    .append('\n');
        } else {
            sb.append("accept (only if the change is intended, not in CI): ./spacetow golden verify --only ")
                    .append(entry.name()).append(" && ./spacetow golden accept ").append(entry.name())
                    .append(" (or golden update --only ").append(entry.name()).append(")\n");
        }
        return sb.toString();
    }

    private GoldenResult failure(GoldenEntry entry, GoldenResult.Status status, long updates, String summary,
            String details, DiffReport report, long start) {
        boolean kept = status == GoldenResult.Status.DIVERGED || status == GoldenResult.Status.NEW;
        return new GoldenResult(entry, status, updates, summary, details, report, millis(start),
                kept ? freshTrace(entry) : null);
    }

    private static long millis(long start) {
        return (System.nanoTime() - start) / 1_000_000;
    }
}
