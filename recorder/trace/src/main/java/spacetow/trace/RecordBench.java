package spacetow.trace;

import crappy.world.Preset;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * The figures of {@code spacetow bench record}: for each level's completing fixture script and for
 * a scene of 1000 bodies, at the engine defaults and at the {@code fast} preset, the cost of
 * recording on the simulating thread (its CPU time in a recorded run against the same run
 * unrecorded, and per update; chunk building, compression and writing run on the writer thread,
 * whose time is not counted; CPU time, since the machines this runs on are shared and wall time
 * is disturbed far more), the bytes allocated per update on the simulating thread beyond the plain
 * run, format 2's size against format 1's (per moving body per update, and per simulated minute),
 * and replay plus verify speed of both formats. Each figure is the median of {@code runs} after
 * one warm-up round; a last row records a long play (a crash every 10 s) once, for its bytes per
 * simulated minute. Clocks are read here only, around whole runs, never inside the simulation.
 */
public final class RecordBench {
    private static final com.sun.management.ThreadMXBean THREADS =
            (com.sun.management.ThreadMXBean) ManagementFactory.getThreadMXBean();
    private static final int SCENE_BODIES = 1000;
    private static final int SCENE_UPDATES = 300;
    /** Long play: three simulated minutes of level 1 at 50 updates per second (its debris makes it slow). */
    private static final int LONG_PLAY_UPDATES = 3 * 60 * 50;
    /** Long play's crash period (10 s) and release delay, as {@code bench long-play} presses its keys. */
    private static final int CRASH_PERIOD = 500;
    private static final int RELEASE_AFTER = 2;
    /** The zstd level of golden/manifest.json's recording options. */
    private static final int GOLDEN_ZSTD_LEVEL = 19;

    private RecordBench() {
    }

    public static void report(PrintWriter out, Path root, int runs) throws IOException {
        Path dir = Files.createTempDirectory("record-bench");
        out.printf(Locale.ROOT, "%-9s %-7s %7s %9s %9s %9s %9s %10s %9s %9s %8s %9s %9s %9s %9s%n", "run", "preset",
                "updates", "plain ms", "record ms", "overhead", "us/update", "alloc B/u", "v1 KiB", "v2 KiB",
                "v2/v1", "B/body/u", "KiB/min", "replay v1", "replay v2");
        for (String preset : List.of("default", "fast")) {
            Map<String, String> overrides = preset.equals("default") ? Map.of() : overrides(Preset.named(preset));
            for (int level = 1; level <= 3; level++) {
                Path scriptFile = root.resolve("fixtures/inputs/level" + level + "-complete.txt");
                String text = Files.readString(scriptFile);
                InputScript script = InputScript.parse(scriptFile.toString(), text);
                RunInfo run = Runs.level(level, scriptFile.getFileName().toString(), text, overrides, 0);
                measure(out, dir, new Bench("level" + level, preset, run, script.frames(), script.size(), false), runs);
                if (level == 1) {
                    measure(out, dir, new Bench("level1 +c", preset, run, script.frames(), script.size(), true), runs);
                }
            }
            RunInfo scene = Runs.scene("rain-" + SCENE_BODIES + ".json", rain(SCENE_BODIES), overrides);
            measure(out, dir, new Bench(SCENE_BODIES + " body", preset, scene, List.of(), SCENE_UPDATES, false), runs);
        }
        Bench longPlay = new Bench("long play", "default", Runs.level(1, "long-play.txt", "", Map.of(), 0),
                longPlayFrames(), LONG_PLAY_UPDATES, false);
        longPlay.print(out, longPlay.measure(dir, 1));
        out.println("level1 +c = level 1 recorded with --contacts (format 1 has no contacts: its v1 column is without);"
                + " plain, record: CPU ms of the simulating thread (median); replay = read + re-simulate + compare,"
                + " wall ms; alloc = bytes allocated per update on the simulating thread beyond the plain run;"
                + " KiB/min = format-2 KiB per simulated minute; " + SCENE_BODIES + " body = circles raining into a"
                + " box for " + SCENE_UPDATES + " updates; long play = level 1 for " + LONG_PLAY_UPDATES / 3000
                + " simulated minutes with a crash every 10 s (the key presses of bench long-play), measured once");
        out.flush();
    }

    /** Where the bytes of the level 1 golden go ({@link TraceSizes}), at the goldens' zstd level. */
    public static void sizes(PrintWriter out, Path root) throws IOException {
        TraceSizes.report(out, root.resolve("golden/level1-complete.mcap"), GOLDEN_ZSTD_LEVEL);
    }

    private static void measure(PrintWriter out, Path dir, Bench bench, int runs) throws IOException {
        bench.measure(dir, 1);
        bench.print(out, bench.measure(dir, runs));
        out.flush();
    }

    /** One benchmarked run: a label, its preset's name, the run and its frames, and whether contacts are recorded. */
    private record Bench(String label, String preset, RunInfo run, List<InputFrame> frames, long updates,
            boolean contacts) {
        Path file(Path dir, int version) {
            return dir.resolve(label.replace(' ', '-').replace("+", "") + "-" + preset + "-v" + version + ".mcap");
        }

        /** Medians of {@code runs} measurements: plain, recorded, allocated, replay v1, replay v2. */
        Figures measure(Path dir, int runs) throws IOException {
            long[][] figures = new long[5][runs];
            long thread = Thread.currentThread().getId();
            RecordingOptions options = RecordingOptions.defaults().withContacts(contacts);
            for (int r = 0; r < runs; r++) {
                long a0 = THREADS.getThreadAllocatedBytes(thread);
                long t0 = THREADS.getCurrentThreadCpuTime();
                Simulation s = Simulations.build(run);
                for (int k = 0; k < updates; k++) {
                    s.step(k < frames.size() ? frames.get(k) : InputFrame.NONE);
                }
                long t1 = THREADS.getCurrentThreadCpuTime();
                long a1 = THREADS.getThreadAllocatedBytes(thread);
                Recorder.record(run, frames, updates, options, file(dir, 2));
                long t2 = THREADS.getCurrentThreadCpuTime();
                long a2 = THREADS.getThreadAllocatedBytes(thread);
                Recorder.record(run, frames, updates, options.withContacts(false).withFormatVersion(TraceFormat.VERSION_1),
                        file(dir, 1));
                figures[0][r] = t1 - t0;
                figures[1][r] = t2 - t1;
                figures[2][r] = (a2 - a1) - (a1 - a0);
                figures[3][r] = replay(file(dir, 1));
                figures[4][r] = replay(file(dir, 2));
            }
            long bodyUpdates = 0;
            for (StateRecord state : TraceReader.read(file(dir, 2)).states().values()) {
                bodyUpdates += state.bodies().size();
            }
            return new Figures(median(figures[0]), median(figures[1]), median(figures[2]), median(figures[3]),
                    median(figures[4]), Files.size(file(dir, 1)), Files.size(file(dir, 2)), bodyUpdates);
        }

        void print(PrintWriter out, Figures f) {
            double minutes = updates * run.config().deltaT() / 60.0;
            out.printf(Locale.ROOT, "%-9s %-7s %7d %9.1f %9.1f %8.2fx %9.2f %10.0f %9.1f %9.1f %7.1f%% %9.1f %9.1f"
                    + " %9.1f %9.1f%n", label, preset, updates, f.plain / 1e6, f.recorded / 1e6,
                    (double) f.recorded / f.plain, (f.recorded - f.plain) / 1e3 / updates,
                    (double) f.allocated / updates, f.v1Bytes / 1024.0, f.v2Bytes / 1024.0,
                    100.0 * f.v2Bytes / f.v1Bytes, (double) f.v2Bytes / f.bodyUpdates, f.v2Bytes / 1024.0 / minutes,
                    f.replay1 / 1e6, f.replay2 / 1e6);
        }
    }

    private record Figures(long plain, long recorded, long allocated, long replay1, long replay2, long v1Bytes,
            long v2Bytes, long bodyUpdates) {
    }

    /**
     * A scene of {@code n} circles raining into an open box, ten abreast and slightly staggered so
     * that they tumble and collide: every moving value changes every update.
     */
    static String rain(int n) {
        StringBuilder s = new StringBuilder("{\"format\": \"crappy-scene\", \"version\": 1, \"name\": \"rain\","
                + " \"world\": {\"gravity\": [0, -9.81], \"deltaT\": 0.02, \"iterations\": 10, \"substeps\": 1},"
                + " \"bodies\": [");
        s.append("{\"name\": \"floor\", \"type\": \"static\", \"shape\": {\"kind\": \"line\", \"start\": [-12, 0],"
                + " \"end\": [12, 0]}},");
        s.append("{\"name\": \"left\", \"type\": \"static\", \"shape\": {\"kind\": \"line\", \"start\": [-12, 0],"
                + " \"end\": [-12, 500]}},");
        s.append("{\"name\": \"right\", \"type\": \"static\", \"shape\": {\"kind\": \"line\", \"start\": [12, 0],"
                + " \"end\": [12, 500]}}");
        for (int i = 0; i < n; i++) {
            s.append(String.format(Locale.ROOT, ", {\"name\": \"drop %d\", \"type\": \"dynamic\", \"position\": [%.2f, %.2f],"
                    + " \"shape\": {\"kind\": \"circle\", \"radius\": 0.4}, \"restitution\": 0.3}", i,
                    -10 + 2.0 * (i % 10) + 0.1 * ((i / 10) % 3), 1 + 1.0 * (i / 10)));
        }
        return s.append("]}").toString();
    }

    /** A key pressed at the start of every crash period (the respawn) and a little later (the release). */
    private static List<InputFrame> longPlayFrames() {
        List<InputFrame> frames = new ArrayList<>(LONG_PLAY_UPDATES);
        for (int k = 0; k < LONG_PLAY_UPDATES; k++) {
            int phase = k % CRASH_PERIOD;
            frames.add(phase == 0 || phase == RELEASE_AFTER ? new InputFrame(true, false, false, false, false)
                    : InputFrame.NONE);
        }
        return frames;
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
