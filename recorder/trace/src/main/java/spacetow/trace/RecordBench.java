package spacetow.trace;

import crappy.world.Preset;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import spacetow.input.InputScript;

/**
 * The figures of {@code spacetow bench record}: for each level's completing fixture script at the
 * engine defaults and at the {@code fast} preset, the cost of recording on the simulating thread
 * (its CPU time in a recorded run against the same run unrecorded, and per update; chunk building,
 * compression and writing run on the writer thread, whose time is not counted; CPU time, since the
 * machines this runs on are shared and wall time is disturbed far more), the bytes allocated per update on the simulating thread
 * beyond the plain run, format 2's size against format 1's (and bytes per moving body per update),
 * and replay plus verify speed of both formats. Each figure is the median of {@code runs} after one
 * warm-up round. Clocks are read here only, around whole runs, never inside the simulation.
 */
public final class RecordBench {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();

    private RecordBench() {
    }

    public static void report(PrintWriter out, Path root, int runs) throws IOException {
        Path dir = Files.createTempDirectory("record-bench");
        out.printf(Locale.ROOT, "%-7s %-7s %7s %9s %9s %9s %9s %10s %9s %9s %8s %9s %9s %9s%n", "level", "preset",
                "updates", "plain ms", "record ms", "overhead", "us/update", "alloc B/u", "v1 KiB", "v2 KiB",
                "v2/v1", "B/body/u", "replay v1", "replay v2");
        for (String preset : List.of("default", "fast")) {
            for (int level = 1; level <= 3; level++) {
                measure(out, root, dir, level, preset, 1, false);
                measure(out, root, dir, level, preset, runs, true);
                out.flush();
            }
        }
        out.println("plain, record: CPU ms of the simulating thread (median); replay = read + re-simulate + compare,"
                + " wall ms; alloc = bytes allocated per update on the simulating thread beyond the plain run");
    }

    private static void measure(PrintWriter out, Path root, Path dir, int level, String preset, int runs, boolean print)
            throws IOException {
        Path scriptFile = root.resolve("fixtures/inputs/level" + level + "-complete.txt");
        String text = Files.readString(scriptFile);
        InputScript script = InputScript.parse(scriptFile.toString(), text);
        Map<String, String> overrides = preset.equals("default") ? Map.of() : overrides(Preset.named(preset));
        RunInfo run = Runs.level(level, scriptFile.getFileName().toString(), text, overrides, 0);
        Path v1 = dir.resolve("l" + level + "-v1.mcap");
        Path v2 = dir.resolve("l" + level + "-v2.mcap");
        RecordingOptions options = RecordingOptions.defaults();
        long[] plain = new long[runs];
        long[] recorded = new long[runs];
        long[] allocated = new long[runs];
        long[] replay1 = new long[runs];
        long[] replay2 = new long[runs];
        long thread = Thread.currentThread().getId();
        for (int r = 0; r < runs; r++) {
            long a0 = THREADS.getThreadAllocatedBytes(thread);
            long t0 = THREADS.getCurrentThreadCpuTime();
            Simulation s = Simulations.build(run);
            for (int k = 0; k < script.size(); k++) {
                s.step(script.frame(k));
            }
            long t1 = THREADS.getCurrentThreadCpuTime();
            long a1 = THREADS.getThreadAllocatedBytes(thread);
            Recorder.record(run, script.frames(), script.size(), options, v2);
            long t2 = THREADS.getCurrentThreadCpuTime();
            long a2 = THREADS.getThreadAllocatedBytes(thread);
            Recorder.record(run, script.frames(), script.size(), options.withFormatVersion(TraceFormat.VERSION_1), v1);
            plain[r] = t1 - t0;
            recorded[r] = t2 - t1;
            allocated[r] = (a2 - a1) - (a1 - a0);
            replay1[r] = replay(v1);
            replay2[r] = replay(v2);
        }
        if (!print) {
            return;
        }
        Trace trace = TraceReader.read(v2);
        long bodyUpdates = 0;
        for (StateRecord state : trace.states().values()) {
            bodyUpdates += state.bodies().size();
        }
        long n = script.size();
        out.printf(Locale.ROOT, "%-7s %-7s %7d %9.1f %9.1f %8.2fx %9.2f %10.0f %9.1f %9.1f %7.1f%% %9.1f %9.1f %9.1f%n",
                "level" + level, preset, n, median(plain) / 1e6, median(recorded) / 1e6,
                (double) median(recorded) / median(plain), (median(recorded) - median(plain)) / 1e3 / n,
                (double) median(allocated) / n, Files.size(v1) / 1024.0, Files.size(v2) / 1024.0,
                100.0 * Files.size(v2) / Files.size(v1), (double) Files.size(v2) / bodyUpdates,
                median(replay1) / 1e6, median(replay2) / 1e6);
    }

    private static Map<String, String> overrides(Preset p) {
        return Map.of("iterations", Integer.toString(p.iterations()), "substeps", Integer.toString(p.substeps()),
                "integrator", p.integrator().name(),
                "velocityPasses", Integer.toString(p.contacts().velocityPasses()),
                "positionPasses", Integer.toString(p.contacts().positionPasses()),
                "impulseTiming", p.contacts().timing().name());
    }

    private static long replay(Path file) throws IOException {
        long t0 = System.nanoTime();
        if (new Replayer(TraceReader.read(file)).replay().divergence() != null) {
            throw new IllegalStateException(file + " diverged on replay");
        }
        return System.nanoTime() - t0;
    }

    private static long median(long[] values) {
        long[] sorted = values.clone();
        Arrays.sort(sorted);
        return sorted[sorted.length / 2];
    }
}
