/**
 * Seeded mutation fuzzing of the readers of user files: MCAP files, level files and input
 * scripts. A {@link spacetow.fuzz.Fuzzer} mutates a {@link spacetow.fuzz.FuzzTarget}'s valid
 * corpus, runs each case with a time bound, and reports any case that ends in anything but the
 * target's documented exception. The test suite runs ten thousand cases per target;
 * {@code spacetow bench fuzz} runs a million.
 */
package spacetow.fuzz;
