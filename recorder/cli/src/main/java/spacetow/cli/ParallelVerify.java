package spacetow.cli;

import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import spacetow.golden.GoldenEntry;
import spacetow.golden.GoldenResult;
import spacetow.golden.GoldenVerifier;

/**
 * Verifies goldens {@code jobs} at a time. Each golden is simulated by one thread from its own
 * world (no state is shared between simulations), and the results come back in the entries'
 * order, so the output is the same whatever the number of jobs and however they interleave.
 */
final class ParallelVerify {
    private final GoldenVerifier verifier;
    private final List<GoldenEntry> entries;
    private final int jobs;
    private final Progress progress;
    /** Updates each entry has reached, and their sum: what the progress shows. */
    private final long[] reached;
    private long done;

    ParallelVerify(GoldenVerifier verifier, List<GoldenEntry> entries, int jobs, Progress progress) {
        this.verifier = verifier;
        this.entries = entries;
        this.jobs = Math.max(1, Math.min(jobs, Math.max(1, entries.size())));
        this.progress = progress;
        this.reached = new long[entries.size()];
    }

    /** The updates the entries run in all (their scripts' lengths), for the progress total. */
    static long updates(GoldenVerifier verifier, List<GoldenEntry> entries) {
        long total = 0;
        for (GoldenEntry entry : entries) {
            total += verifier.updates(entry);
        }
        return total;
    }

    List<GoldenResult> run() {
        ExecutorService pool = Executors.newFixedThreadPool(jobs, task -> {
            Thread t = new Thread(task, "golden-verify");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<GoldenResult>> futures = new ArrayList<>();
            for (int i = 0; i < entries.size(); i++) {
                int index = i;
                futures.add(pool.submit(() -> verify(index)));
            }
            List<GoldenResult> results = new ArrayList<>();
            for (Future<GoldenResult> f : futures) {
                results.add(get(f));
            }
            return results;
        } finally {
            pool.shutdownNow();
        }
    }

    private GoldenResult verify(int index) {
        GoldenEntry entry = entries.get(index);
        GoldenResult result = verifier.verify(entry, update -> reach(index, update));
        reach(index, verifier.updates(entry));
        return result;
    }

    /** Entry {@code index} has reached {@code update}; deterministic output does not depend on it (display only). */
    private synchronized void reach(int index, long update) {
        done += Math.max(0, update - reached[index]);
        reached[index] = Math.max(reached[index], update);
        progress.stepTo(done);
    }
    private static GoldenResult get(Future<GoldenResult> future) {
        try {
            return future.get();
        } catch (InterruptedException e) {
            Thread.currentThread().interrupt();
            throw new IllegalStateException("golden verify interrupted", e);
        } catch (ExecutionException e) {
            if (e.getCause() instanceof RuntimeException r) {
                throw r;
            }
            throw new IllegalStateException(e.getCause());
        }
    }
}
