package spacetow.cli;

import java.io.PrintWriter;
import java.util.ArrayList;
import java.util.List;
import java.util.concurrent.ExecutionException;
import java.util.concurrent.ExecutorService;
import java.util.concurrent.Executors;
import java.util.concurrent.Future;
import java.util.concurrent.atomic.AtomicInteger;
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
    /** Where progress goes (a terminal), or null. */
    private final PrintWriter progress;
    private final AtomicInteger done = new AtomicInteger();

    ParallelVerify(GoldenVerifier verifier, List<GoldenEntry> entries, int jobs, PrintWriter progress) {
        this.verifier = verifier;
        this.entries = entries;
        this.jobs = Math.max(1, Math.min(jobs, Math.max(1, entries.size())));
        this.progress = progress;
    }

    List<GoldenResult> run() {
        ExecutorService pool = Executors.newFixedThreadPool(jobs, task -> {
            Thread t = new Thread(task, "golden-verify");
            t.setDaemon(true);
            return t;
        });
        try {
            List<Future<GoldenResult>> futures = new ArrayList<>();
            for (GoldenEntry entry : entries) {
                futures.add(pool.submit(() -> verify(entry)));
            }
            List<GoldenResult> results = new ArrayList<>();
            for (Future<GoldenResult> f : futures) {
                results.add(get(f));
            }
            return results;
        } finally {
            pool.shutdownNow();
            if (progress != null) {
                progress.print("\r" + " ".repeat(72) + "\r");
                progress.flush();
            }
        }
    }

    private GoldenResult verify(GoldenEntry entry) {
        GoldenResult result = verifier.verify(entry, update -> {
            if (progress != null && jobs == 1) {
                show("golden " + (done.get() + 1) + "/" + entries.size() + ": " + entry.label() + ", update " + update);
            }
        });
        int n = done.incrementAndGet();
        if (progress != null) {
            show("golden: " + n + " of " + entries.size() + " done (" + jobs + " at a time), last " + entry.label());
        }
        return result;
    }

    private synchronized void show(String line) {
        progress.print("\r" + line + " ");
        progress.flush();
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
