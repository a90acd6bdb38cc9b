/**
 * Traces: recorded runs of a SpaceTow level or a plain engine scene as MCAP files
 * (docs/trace-format.md), and their re-simulation.
 *
 * <ul>
 *   <li>{@link spacetow.trace.Runs} and {@link spacetow.trace.RunInfo}: what a run is built from
 *       (level or scene text, world configuration, seed, input source).</li>
 *   <li>{@link spacetow.trace.Recorder}: runs the simulation and writes the trace through
 *       {@code TraceOutput} (format 2 by default, format 1 on request); it only reads the simulation, so states are the same with and without
 *       recording.</li>
 *   <li>{@link spacetow.trace.TraceReader} and {@link spacetow.trace.Trace}: a trace read and
 *       checked; {@link spacetow.trace.TraceStream}: one walked update by update, read a chunk at a
 *       time, so that replaying or comparing it takes the memory of a window, not of the trace
 *       (both are {@link spacetow.trace.TraceUpdates}).</li>
 *   <li>{@link spacetow.trace.Replayer}: re-simulates a trace and reports the first
 *       {@link spacetow.trace.Divergence}.</li>
 * </ul>
 *
 * <p>Doubles are stored and compared by their raw bits ({@link spacetow.trace.DoubleBits}), never
 * by decimal text. Every ordering (bodies, events, JSON fields, map keys) is fixed, so the same run
 * gives the same bytes.
 */
package spacetow.trace;
