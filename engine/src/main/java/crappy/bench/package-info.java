/**
 * Benchmarks of the engine, as plain entry points a command line can call: they measure, they do
 * not assert. {@link crappy.bench.UpdateBenchmark} measures allocation and time per update.
 */
package crappy.bench;
