package spacetow.golden;

import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.function.LongConsumer;
import spacetow.mcap.McapFormatException;
import spacetow.trace.ReplayResult;
import spacetow.trace.Replayer;
import spacetow.trace.Trace;
import spacetow.trace.TraceFormatException;
import spacetow.trace.TraceReader;
import spacetow.trace.diff.DiffReport;
import spacetow.trace.diff.DiffText;
import spacetow.trace.diff.Tolerance;
import spacetow.trace.diff.TraceDiff;

/**
 * Verifies goldens against what the code records today. Fast path: when the golden was recorded
 * from exactly today's run (same level text, script, configuration, seed and recording options),
 * a replay of its inputs that matches every state hash, event and keyframe proves the fresh run
 * identical. Otherwise — a different run, or any divergence — the entry is recorded afresh into
 * {@code target/golden-actual/} and diffed against the golden in exact mode, so the failure
 * names the first divergent update, body and field, with the growth of the error after it.
 */
public final class GoldenVerifier {
    private final GoldenRepo repo;

    public GoldenVerifier(GoldenRepo repo) {
        this.repo = repo;
    }

    public GoldenResult verify(GoldenEntry entry) {
        return verify(entry, update -> {
        });
    }

    /** The updates {@code entry} runs (its script's length), for progress displays; 0 when it cannot be read. */
    public long updates(GoldenEntry entry) {
        try {
            return GoldenRecording.of(repo, entry).updates();
        } catch (GoldenException e) {
            return 0;
        }
    }

    /** Verifies one entry; {@code progress} hears the update reached now and then (display only). */
    public GoldenResult verify(GoldenEntry entry, LongConsumer progress) {
        long start = System.nanoTime();
        Path golden = repo.golden(entry);
        if (!Files.exists(golden)) {
            return failure(entry, GoldenResult.Status.MISSING, 0, "golden " + repo.relative(golden) + " is missing",
                    "golden " + repo.relative(golden) + " is listed in the manifest but missing.\n" + commands(entry, false),
                    null, start);
        }
        try {
            GoldenRecording today = GoldenRecording.of(repo, entry);
            Trace expected = TraceReader.read(golden);
            if (sameRun(expected, today)) {
                ReplayResult replay = new Replayer(expected).replay(1, progress);
                if (replay.matches()) {
                    Files.deleteIfExists(repo.actual(entry));
                    return new GoldenResult(entry, GoldenResult.Status.OK, expected.updates(), "ok", "", null,
                            millis(start));
                }
            }
            Path actualFile = repo.actual(entry);
            today.record(repo, actualFile);
            Trace actual = TraceReader.read(actualFile);
            DiffReport report = TraceDiff.compare(expected, actual, Tolerance.exact(), repo.relative(golden),
                    repo.relative(actualFile));
            if (report.same()) {
                // Only the replay saw a difference (it also checks keyframes of scenes resumed
                // from); keep the fresh trace and say so rather than pass.
                return failure(entry, GoldenResult.Status.DIVERGED, expected.updates(),
                        "replay diverged but the fresh recording matches", "the replay of " + repo.relative(golden)
                                + " diverged, but a fresh recording diffs the same.\n" + commands(entry, true),
                        report, start);
            }
            return failure(entry, GoldenResult.Status.DIVERGED, expected.updates(), oneLine(report),
                    entry.label() + ": the fresh run differs from the golden\n" + DiffText.render(report)
                            + commands(entry, true), report, start);
        } catch (GoldenException e) {
            return failure(entry, GoldenResult.Status.BROKEN, 0, e.getMessage(), e.getMessage() + "\n", null, start);
        } catch (McapFormatException | TraceFormatException | spacetow.input.FormatException e) {
            String message = repo.relative(golden) + " is not a readable trace: " + e.getMessage();
            return failure(entry, GoldenResult.Status.BROKEN, 0, message, message + "\n" + commands(entry, false), null,
                    start);
        } catch (IOException e) {
            String message = "cannot read or write a trace of " + entry.label() + ": " + e.getMessage();
            return failure(entry, GoldenResult.Status.BROKEN, 0, message, message + "\n", null, start);
        }
    }

    /** Whether the golden was recorded from exactly the run the entry describes today. */
    private boolean sameRun(Trace golden, GoldenRecording today) {
        return golden.run().equals(today.run()) && golden.updates() == today.updates()
                && golden.stateEvery() == repo.manifest().recording().stateEvery()
                && golden.keyframeEvery() == repo.manifest().recording().keyframeEvery();
    }

    /** "first divergence at update 318 (t = 6.360 s), body 1 (ship), field vx: 0.1 -> 0.10000000000000002". */
    static String oneLine(DiffReport report) {
        var d = report.first();
        return "first divergence: " + d.kind().key() + " at " + d.where() + ": expected " + cut(d.expected())
                + ", got " + cut(d.actual());
    }

    private static String cut(String text) {
        return text.length() <= 60 ? text : text.substring(0, 60) + "...";
    }

    private String commands(GoldenEntry entry, boolean withActual) {
        StringBuilder sb = new StringBuilder();
        sb.append("reproduce: ./spacetow golden verify --only ").append(entry.name()).append('\n');
        if (withActual) {
            sb.append("inspect:   ./spacetow diff ").append(repo.relative(repo.golden(entry))).append(' ')
                    .append(repo.relative(repo.actual(entry))).append(" --plot target/").append(entry.name())
                    .append("-error.png\n");
        }
        sb.append("accept (only if the change is intended): ./spacetow golden update --only ").append(entry.name())
                .append('\n');
        return sb.toString();
    }

    private static GoldenResult failure(GoldenEntry entry, GoldenResult.Status status, long updates, String summary,
            String details, DiffReport report, long start) {
        return new GoldenResult(entry, status, updates, summary, details, report, millis(start));
    }

    private static long millis(long start) {
        return (System.nanoTime() - start) / 1_000_000;
    }
}
