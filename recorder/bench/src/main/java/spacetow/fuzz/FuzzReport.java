package spacetow.fuzz;

import java.util.List;

/**
 * The outcome of a fuzzing run.
 *
 * @param target the target's name
 * @param seed the run's seed; case i is mutated with {@link Fuzzer#caseSeed(long, long)}
 * @param firstCase the first case number run
 * @param cases cases run
 * @param accepted cases read without error
 * @param rejected cases rejected with the documented exception
 * @param failures cases that threw anything else, hung or ran out of memory (at most
 *     {@link Fuzzer#MAX_FAILURES}, each naming its case number)
 * @param slowestCase the case that took longest
 * @param slowestNanos how long it took
 * @param elapsedNanos the whole run's time
 */
public record FuzzReport(String target, long seed, long firstCase, long cases, long accepted, long rejected,
        List<String> failures, long slowestCase, long slowestNanos, long elapsedNanos) {
    public boolean ok() {
        return failures.isEmpty();
    }

    /** Cases per second of the run. */
    public double casesPerSecond() {
        return elapsedNanos == 0 ? 0 : cases * 1e9 / elapsedNanos;
    }
}
