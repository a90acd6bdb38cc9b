package spacetow.trace;

import java.io.IOException;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.Arrays;
import java.util.Locale;
import java.util.Map;
import spacetow.input.InputScript;

/**
 * Measures, for each level's completing fixture script: recording overhead (wall time of a
 * recorded run ÷ the same run unrecorded), trace size per simulated minute (default options, and
 * with the Foxglove channels), and replay speed (simulated seconds per wall second, reading the
 * file included). Usage: {@code TraceBench [repository root] [runs]}; each figure is the median of
 * {@code runs} after two warm-up rounds over all levels. Times are the thread's CPU time, which
 * other processes on a shared machine disturb far less than wall time; the replay speed is also
 * given per wall second. Clocks are read here only, around whole runs, never inside the simulation.
 */
public final class TraceBench {
    private TraceBench() {
    }

    public static void main(String[] args) throws IOException {
        Path root = Path.of(args.length > 0 ? args[0] : ".");
        int runs = args.length > 1 ? Integer.parseInt(args[1]) : 3;
        Path dir = Files.createTempDirectory("trace-bench");
        System.out.printf(Locale.ROOT, "%-7s %7s %10s %10s %9s %12s %10s %14s %15s%n", "level", "updates",
                "plain ms", "record ms", "overhead", "KiB/sim min", "+foxglove", "replay sim s/s",
                "(per wall s)");
        for (int warm = 0; warm < 2; warm++) {
            for (int level = 1; level <= 3; level++) {
                measure(root, dir, level, 1, false);
            }
        }
        for (int level = 1; level <= 3; level++) {
            measure(root, dir, level, runs, true);
        }
    }

    private static void measure(Path root, Path dir, int level, int runs, boolean print) throws IOException {
        Path scriptFile = root.resolve("fixtures/inputs/level" + level + "-complete.txt");
        String text = Files.readString(scriptFile);
        InputScript script = InputScript.parse(scriptFile.toString(), text);
        RunInfo run = Runs.level(level, scriptFile.getFileName().toString(), text, Map.of(), 0);
        Path plainOut = dir.resolve("l" + level + ".mcap");
        Path foxOut = dir.resolve("l" + level + "-fox.mcap");
        long[] plain = new long[runs];
        long[] recorded = new long[runs];
        long[] replay = new long[runs];
        long[] replayWall = new long[runs];
        for (int r = 0; r < runs; r++) {
            long t0 = cpu();
            Simulation s = Simulations.build(run);
            for (int k = 0; k < script.size(); k++) {
                s.step(script.frame(k));
            }
            long t1 = cpu();
            Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults(), plainOut);
            long t2 = cpu();
            long w2 = System.nanoTime();
            if (new Replayer(TraceReader.read(plainOut)).replay().divergence() != null) {
                throw new IllegalStateException("level " + level + " diverged on replay");
            }
            long t3 = cpu();
            long w3 = System.nanoTime();
            plain[r] = t1 - t0;
            recorded[r] = t2 - t1;
            replay[r] = t3 - t2;
            replayWall[r] = w3 - w2;
        }
        if (!print) {
            return;
        }
        Recorder.record(run, script.frames(), script.size(), RecordingOptions.defaults().withFoxglove(true), foxOut);
        double simSeconds = script.size() * run.config().deltaT();
        double minutes = simSeconds / 60.0;
        System.out.printf(Locale.ROOT, "%-7s %7d %10.0f %10.0f %8.3fx %12.0f %10.0f %14.1f %15.1f%n", "level" + level,
                script.size(), median(plain) / 1e6, median(recorded) / 1e6,
                (double) median(recorded) / median(plain), Files.size(plainOut) / 1024.0 / minutes,
                Files.size(foxOut) / 1024.0 / minutes, simSeconds / (median(replay) / 1e9), simSeconds / (median(replayWall) / 1e9));
    }

    private static long cpu() {
        return ManagementFactory.getThreadMXBean().getCurrentThreadCpuTime();
    }

    private static long median(long[] values) {
        long[] sorted = values.clone();
        Arrays.sort(sorted);
        return sorted[sorted.length / 2];
    }
}
