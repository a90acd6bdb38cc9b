package spacetow.fuzz;

import java.util.ArrayList;
import java.util.List;
import java.util.function.LongConsumer;

/**
 * Runs seeded mutations of a target's corpus through the target and sorts every case into
 * accepted, rejected with the documented exception, or a failure: any other exception or error
 * (out of memory included), or a case that runs past the per-case time bound (a hang; the run
 * stops there, since the hung case cannot be stopped safely).
 *
 * <p>Cases run on one worker thread, in order, so a run is reproducible from its seed; this thread
 * only watches the clock. Case i uses the corpus entry {@code i % corpus size}.
 */
public final class Fuzzer {
    /** Failures kept in a report; the run goes on counting after that. */
    public static final int MAX_FAILURES = 10;
    private static final long WATCH_MILLIS = 50;

    private final FuzzTarget target;
    private final long caseLimitNanos;

    /** @param caseLimitMillis how long one case may run before it counts as a hang */
    public Fuzzer(FuzzTarget target, long caseLimitMillis) {
        if (caseLimitMillis < 1) {
            throw new IllegalArgumentException("case time limit must be >= 1 ms but was " + caseLimitMillis);
        }
        this.target = target;
        this.caseLimitNanos = caseLimitMillis * 1_000_000L;
    }

    /** The seed of case {@code index} of a run seeded {@code seed}: each case reproducible alone. */
    public static long caseSeed(long seed, long index) {
        return seed + index * 0x9E3779B97F4A7C15L;
    }

    /** Runs cases {@code firstCase} .. {@code firstCase + cases - 1} of the run seeded {@code seed}. */
    public FuzzReport run(long seed, long firstCase, long cases) {
        return run(seed, firstCase, cases, done -> {
        });
    }

    /** As {@link #run(long, long, long)}; {@code progress} hears the number of cases done now and then (display only). */
    public FuzzReport run(long seed, long firstCase, long cases, LongConsumer progress) {
        List<Mutator> mutators = new ArrayList<>();
        for (byte[] input : target.corpus()) {
            mutators.add(new Mutator(input, target.text()));
        }
        Worker worker = new Worker(mutators, seed, firstCase, cases);
        Thread thread = new Thread(worker, "fuzz-" + target.name());
        thread.setDaemon(true);
        long start = System.nanoTime();
        thread.start();
        String hang = watch(thread, worker, progress);
        long elapsed = System.nanoTime() - start;
        synchronized (worker) {
            List<String> failures = new ArrayList<>(worker.failures);
            if (hang != null && failures.size() < MAX_FAILURES) {
                failures.add(hang);
            }
            return new FuzzReport(target.name(), seed, firstCase, worker.done, worker.accepted, worker.rejected,
                    List.copyOf(failures), worker.slowestCase, worker.slowestNanos, elapsed);
        }
    }

    /** Waits for the worker; returns a hang description when a case overruns the bound, else null. */
    private String watch(Thread thread, Worker worker, LongConsumer progress) {
        while (thread.isAlive()) {
            try {
                thread.join(WATCH_MILLIS);
            } catch (InterruptedException e) {
                Thread.currentThread().interrupt();
                return "interrupted while case " + worker.current + " ran";
            }
            progress.accept(Math.max(0, worker.current - worker.first));
            long started = worker.caseStarted;
            if (thread.isAlive() && started != 0 && System.nanoTime() - started > caseLimitNanos) {
                worker.stop = true;
                return "case " + worker.current + " (seed " + caseSeed(worker.seed, worker.current) + "): still running after "
                        + caseLimitNanos / 1_000_000 + " ms (a hang)";
            }
        }
        return null;
    }

    /** The case loop, on its own thread. */
    private final class Worker implements Runnable {
        final List<Mutator> mutators;
        final long seed;
        final long first;
        final long count;
        final List<String> failures = new ArrayList<>();
        volatile long current;
        volatile long caseStarted;
        volatile boolean stop;
        long done;
        long accepted;
        long rejected;
        long slowestCase = -1;
        long slowestNanos;

        Worker(List<Mutator> mutators, long seed, long first, long count) {
            this.mutators = mutators;
            this.seed = seed;
            this.first = first;
            this.count = count;
        }

        @Override
        public void run() {
            for (long i = first; i < first + count && !stop; i++) {
                current = i;
                byte[] data = mutators.get((int) (i % mutators.size())).mutate(caseSeed(seed, i));
                long started = System.nanoTime();
                caseStarted = started;
                Throwable failure = null;
                try {
                    target.exercise(data);
                } catch (Throwable t) {
                    failure = t;
                }
                long took = System.nanoTime() - started;
                caseStarted = 0;
                synchronized (this) {
                    record(i, failure, took);
                }
            }
        }

        private void record(long i, Throwable failure, long took) {
            done++;
            if (took > slowestNanos) {
                slowestNanos = took;
                slowestCase = i;
            }
            if (failure == null) {
                accepted++;
            } else if (!(failure instanceof Error) && target.documented(failure)) {
                rejected++;
            } else if (failures.size() < MAX_FAILURES) {
                failures.add("case " + i + " (seed " + caseSeed(seed, i) + "): " + describe(failure));
            }
        }
    }

    /** The failure and where it was thrown. */
    static String describe(Throwable failure) {
        StackTraceElement[] trace = failure.getStackTrace();
        String where = trace.length == 0 ? "" : " at " + trace[0];
        return failure + where;
    }
}
