package spacetow.trace;

import crappy.world.Preset;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import spacetow.files.OutputFile;
import spacetow.input.InputFrame;
import spacetow.input.InputScript;

/**
 * The figures of {@code spacetow bench record}: for each level's completing fixture script and for
 * a scene of 1000 bodies, at the engine defaults and at the {@code fast} preset, the cost of
 * recording on the simulating thread (its CPU time in a recorded run against the same run
 * unrecorded, and per update; creating the file, its opening records, chunk building,
 * compression, writing, the final sync and the rename run on the writer thread, whose time is
 * reported apart, not counted; CPU time, since the machines this runs on are shared and wall time
 * is disturbed far more), the bytes allocated per update on the simulating thread beyond the plain
 * run, format 2's size against format 1's (per moving body per update, and per simulated minute),
 * and replay plus verify speed of both formats. Each figure is the median of {@code runs}
 * measurements after one warm-up measurement; a measurement repeats a run shorter than
 * {@link #MIN_SAMPLE_NANOS} of CPU, alternately plain and recorded, until its plain runs have
 * taken that long, and takes the means (a ratio is still whole recordings against whole plain
 * runs, on the simulating thread); a last row records a long play (a crash every 10 s) once, for its bytes per
 * simulated minute. A second table splits the cost into setup and steady state (CPU and bytes the
 * recording adds per update between updates N/4 and 3N/4, against the encoded message bytes),
 * the writer thread's CPU, wall times, and each row's target and whether it is met. Clocks are
 * read here only, around whole runs and at the two window marks, never inside the simulation.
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
    /** The targets of docs/bench.md: recording overhead at the engine defaults and at fast, and per update on the 2-body level. */
    private static final double DEFAULT_TARGET = 1.15;
    private static final double FAST_TARGET = 1.5;
    private static final double TWO_BODY_US = 1.5;
    /**
     * The least CPU time of the plain runs in one measurement (100 ms): a run shorter than that is
     * repeated, alternately with its recording, until its repetitions have taken that long.
     */
    static final long MIN_SAMPLE_NANOS = 100_000_000L;

    private RecordBench() {
    }

    /** Every row at both presets; see {@link #report(PrintWriter, Path, int, RecordBenchRows)}. */
    public static void report(PrintWriter out, Path root, int runs) throws IOException {
        report(out, root, runs, RecordBenchRows.all());
    }

    /** The two tables for the rows {@code rows} selects (the footnotes whatever the selection). */
    public static void report(PrintWriter out, Path root, int runs, RecordBenchRows rows) throws IOException {
        Path dir = Files.createTempDirectory("record-bench");
        out.printf(Locale.ROOT, "%-9s %-7s %7s %9s %9s %9s %9s %10s %9s %9s %8s %9s %9s %9s %9s%n", "run", "preset",
                "updates", "plain ms", "record ms", "overhead", "us/update", "alloc B/u", "v1 KiB", "v2 KiB",
                "v2/v1", "B/body/u", "KiB/min", "replay v1", "replay v2");
        Map<Bench, Figures> measured = new LinkedHashMap<>();
        for (String preset : RecordBenchRows.PRESETS) {
            Map<String, String> overrides = preset.equals("default") ? Map.of() : overrides(Preset.named(preset));
            for (int level = 1; level <= 3; level++) {
                Path scriptFile = root.resolve("fixtures/inputs/level" + level + "-complete.txt");
                String text = Files.readString(scriptFile);
                InputScript script = InputScript.parse(scriptFile.toString(), text);
                RunInfo run = Runs.level(level, scriptFile.getFileName().toString(), text, overrides, 0);
                measure(out, dir, new Bench("level" + level, preset, run, script.frames(), script.size(), false, false),
                        runs, rows, measured);
                if (level == 1) {
                    measure(out, dir, new Bench("level1 +c", preset, run, script.frames(), script.size(), true, false),
                            runs, rows, measured);
                    measure(out, dir, new Bench("level1 +fc", preset, run, script.frames(), script.size(), true, true),
                            runs, rows, measured);
                }
            }
            RunInfo scene = Runs.scene("rain-" + SCENE_BODIES + ".json", rain(SCENE_BODIES), overrides);
            measure(out, dir, new Bench(SCENE_BODIES + " body", preset, scene, List.of(), SCENE_UPDATES, false, false),
                    runs, rows, measured);
            measure(out, dir, new Bench(SCENE_BODIES + " +f", preset, scene, List.of(), SCENE_UPDATES, false, true),
                    runs, rows, measured);
        }
        out.println("level1 +c = level 1 recorded with --contacts (format 1 has no contacts: its v1 column is without);"
                + " +f, +fc = also with --foxglove (as for the viewer; format 1's Foxglove channels are JSON);"
                + " plain, record: CPU ms of the simulating thread (median of the measurements, each the mean of"
                + " its repetitions: reps, second table); us/update = (record - plain) / updates;"
                + " replay = read + re-simulate + compare, wall ms; alloc = bytes allocated per update on the"
                + " simulating thread beyond the plain run, setup included; KiB/min = format-2 KiB per simulated"
                + " minute; " + SCENE_BODIES + " body = circles raining into a box for " + SCENE_UPDATES + " updates;"
                + " long play (last) = level 1 for " + LONG_PLAY_UPDATES / 3000 + " simulated minutes with a crash"
                + " every 10 s (the key presses of bench long-play), measured once");
        out.println();
        out.printf(Locale.ROOT, "%-9s %-7s %8s %9s %10s %9s %9s %9s %9s %8s %5s %-17s %s%n", "run", "preset",
                "setup ms", "steady us", "steady B/u", "msg B/u", "writer ms", "wall pl", "wall rec", "wall x", "reps",
                "target", "met");
        measured.forEach((bench, figures) -> bench.printDetail(out, figures));
        out.println("setup = the recording's cost outside its steady state on the simulating thread (claiming"
                + " and releasing the output, handing the file to a writer thread, the scene, keyframes outside the window,"
                + " finishing; creating the file, its opening records, its sync and its rename are the writer"
                + " thread's, which the simulating thread waits for without CPU), CPU ms: record - plain - steady x"
                + " updates; steady us,"
                + " steady B/u = CPU us and bytes the recording adds to the simulating thread per update between"
                + " updates N/4 and 3N/4 (keyframes in that window included); msg B/u = encoded message bytes per"
                + " update, the bound on steady B/u; writer ms = CPU of the writer thread (file, opening records,"
                + " chunks, compression, sync, rename); wall pl, wall rec = wall ms plain and recorded, wall x their ratio (the"
                + " writer thread competes for the cores here); reps = plain runs and recordings, alternately, in each"
                + " measurement (median), as many as make the plain runs take " + MIN_SAMPLE_NANOS / 1_000_000
                + " ms of CPU, every figure but replay their mean; target: overhead (record / plain) and, for the"
                + " 2-body level, us/update of the first table; met: both, and steady B/u <= msg B/u");
        if (rows.includes("long play", "default")) {
            out.println();
            out.println("long play (columns of the first table):");
            out.flush();
            Bench longPlay = new Bench("long play", "default", Runs.level(1, "long-play.txt", "", Map.of(), 0),
                    longPlayFrames(), LONG_PLAY_UPDATES, false, false);
            longPlay.print(out, longPlay.measure(dir, 1));
            out.flush();
        }
    }

    /** Where the bytes of the level 1 golden go ({@link TraceSizes}), at the goldens' zstd level. */
    public static void sizes(PrintWriter out, Path root) throws IOException {
        TraceSizes.report(out, root.resolve("golden/level1-complete.mcap"), GOLDEN_ZSTD_LEVEL);
    }

    private static void measure(PrintWriter out, Path dir, Bench bench, int runs, RecordBenchRows rows,
            Map<Bench, Figures> measured) throws IOException {
        if (!rows.includes(bench.label(), bench.preset())) {
            return;
        }
        bench.measure(dir, 1);
        Figures figures = bench.measure(dir, runs);
        bench.print(out, figures);
        measured.put(bench, figures);
        out.flush();
    }

    /** One benchmarked run: a label, its preset's name, the run and its frames, and whether contacts and Foxglove's channels are recorded. */
    private record Bench(String label, String preset, RunInfo run, List<InputFrame> frames, long updates,
            boolean contacts, boolean foxglove) {
        Path file(Path dir, int version) {
            return dir.resolve(label.replace(' ', '-').replace("+", "") + "-" + preset + "-v" + version + ".mcap");
        }

        /**
         * Medians of {@code runs} measurements (see {@link Figures}). Each measurement repeats the
         * plain run and the recording, one after the other, until the plain runs have taken
         * {@link #MIN_SAMPLE_NANOS} of CPU (a longer run once), and takes the means of the
         * repetitions: a run of a few milliseconds is then measured over at least that long, and
         * the plain runs and the recordings it compares ran interleaved, under the same conditions.
         */
        Figures measure(Path dir, int runs) throws IOException {
            long[][] figures = new long[Figures.COUNT][runs];
            RecordingOptions options = RecordingOptions.defaults().withContacts(contacts).withFoxglove(foxglove);
            for (int r = 0; r < runs; r++) {
                long[] sums = new long[Figures.COUNT];
                int repetitions = 0;
                do {
                    long[] f = plainAndRecorded(dir, options);
                    for (int i = 0; i < f.length; i++) {
                        sums[i] += f[i];
                    }
                    repetitions++;
                } while (sums[0] < MIN_SAMPLE_NANOS);
                for (int i = 0; i < sums.length; i++) {
                    figures[i][r] = sums[i] / repetitions;
                }
                figures[Figures.REPETITIONS][r] = repetitions;
                Recorder.record(run, frames, updates, options.withContacts(false).withFormatVersion(TraceFormat.VERSION_1),
                        file(dir, 1));
                figures[Figures.REPLAY_1][r] = replay(file(dir, 1));
                figures[Figures.REPLAY_2][r] = replay(file(dir, 2));
            }
            return summary(dir, figures);
        }

        /**
         * One plain run and one recording (into the format-2 file): the figures of {@link Figures}
         * that they give, by index, the replays' left at zero.
         */
        private long[] plainAndRecorded(Path dir, RecordingOptions options) throws IOException {
            long from = updates / 4;
            long to = 3 * updates / 4;
            long[] plainMarks = new long[4];
            long w0 = System.nanoTime();
            long a0 = THREADS.getCurrentThreadAllocatedBytes();
            long t0 = THREADS.getCurrentThreadCpuTime();
            Simulation s = Simulations.build(run);
            for (int k = 0; k < updates; k++) {
                mark(k + 1, from, to, plainMarks);
                s.step(k < frames.size() ? frames.get(k) : InputFrame.NONE);
            }
            long t1 = THREADS.getCurrentThreadCpuTime();
            long a1 = THREADS.getCurrentThreadAllocatedBytes();
            long w1 = System.nanoTime();
            long[] recordMarks = new long[4];
            long writer0 = BackgroundMcapWriter.writerCpuNanos();
            try (OutputFile out = OutputFile.claim(file(dir, 2), true, List.of())) {
                Recorder.record(run, frames, updates, options, out, k -> mark(k, from, to, recordMarks));
            }
            long t2 = THREADS.getCurrentThreadCpuTime();
            long a2 = THREADS.getCurrentThreadAllocatedBytes();
            long w2 = System.nanoTime();
            long writer = BackgroundMcapWriter.writerCpuNanos() - writer0;
            return new long[] {t1 - t0, t2 - t1, (a2 - a1) - (a1 - a0), 0, 0,
                w1 - w0, w2 - w1, writer, (recordMarks[1] - recordMarks[0]) - (plainMarks[1] - plainMarks[0]),
                (recordMarks[3] - recordMarks[2]) - (plainMarks[3] - plainMarks[2]), 0};
        }

        /** The medians of the measured figures, with the sizes of the files the last measurement wrote. */
        private Figures summary(Path dir, long[][] figures) throws IOException {
            long from = updates / 4;
            long to = 3 * updates / 4;
            long bodyUpdates = 0;
            for (StateRecord state : TraceReader.read(file(dir, 2)).states().values()) {
                bodyUpdates += state.bodies().size();
            }
            long messageBytes = 0;
            for (List<byte[]> messages : TraceSizes.messagesByTopic(file(dir, 2)).values()) {
                for (byte[] m : messages) {
                    messageBytes += m.length;
                }
            }
            long[] medians = new long[Figures.COUNT];
            for (int i = 0; i < medians.length; i++) {
                medians[i] = median(figures[i]);
            }
            return new Figures(medians, Files.size(file(dir, 1)), Files.size(file(dir, 2)), bodyUpdates, messageBytes,
                    to - from);
        }

        void print(PrintWriter out, Figures f) {
            double minutes = updates * run.config().deltaT() / 60.0;
            out.printf(Locale.ROOT, "%-9s %-7s %7d %9.1f %9.1f %8.2fx %9.2f %10.0f %9.1f %9.1f %7.1f%% %9.1f %9.1f"
                    + " %9.1f %9.1f%n", label, preset, updates, f.plain() / 1e6, f.recorded() / 1e6,
                    (double) f.recorded() / f.plain(), (f.recorded() - f.plain()) / 1e3 / updates,
                    (double) f.allocated() / updates, f.v1Bytes / 1024.0, f.v2Bytes / 1024.0,
                    100.0 * f.v2Bytes / f.v1Bytes, (double) f.v2Bytes / f.bodyUpdates, f.v2Bytes / 1024.0 / minutes,
                    f.replay1() / 1e6, f.replay2() / 1e6);
        }

        /** The second table's row: where the cost goes, and the figure each target is checked on. */
        void printDetail(PrintWriter out, Figures f) {
            double overhead = (double) f.recorded() / f.plain();
            double perUpdate = (f.recorded() - f.plain()) / 1e3 / updates;
            double steady = f.steadyCpu() / 1e3 / f.window;
            double setup = (f.recorded() - f.plain() - f.steadyCpu() * (double) updates / f.window) / 1e6;
            double steadyAlloc = (double) f.steadyAlloc() / f.window;
            double messageBytes = (double) f.messageBytes / updates;
            double maxOverhead = preset.equals("fast") ? FAST_TARGET : DEFAULT_TARGET;
            boolean twoBody = label.equals("level1");
            boolean met = overhead <= maxOverhead && (!twoBody || perUpdate <= TWO_BODY_US) && steadyAlloc <= messageBytes;
            out.printf(Locale.ROOT, "%-9s %-7s %8.2f %9.2f %10.0f %9.0f %9.1f %9.1f %9.1f %7.2fx %5d %-17s %s%n",
                    label, preset, setup, steady, steadyAlloc, messageBytes, f.writer() / 1e6, f.plainWall() / 1e6,
                    f.recordedWall() / 1e6, (double) f.recordedWall() / f.plainWall(), f.repetitions(),
                    String.format(Locale.ROOT, "%.2fx%s", maxOverhead, twoBody ? String.format(Locale.ROOT,
                            ", %.1f us/u", TWO_BODY_US) : ""), met ? "yes" : "no");
        }
    }

    /** Samples CPU time and allocation at the start of updates {@code from} and {@code to}: the steady-state window. */
    private static void mark(long update, long from, long to, long[] marks) {
        if (update == from) {
            marks[0] = THREADS.getCurrentThreadCpuTime();
            marks[2] = THREADS.getCurrentThreadAllocatedBytes();
        } else if (update == to) {
            marks[1] = THREADS.getCurrentThreadCpuTime();
            marks[3] = THREADS.getCurrentThreadAllocatedBytes();
        }
    }

    /**
     * Medians of one benchmark's measurements, by index: simulating-thread CPU ns plain and
     * recorded, bytes allocated beyond the plain run, replay wall ns of v1 and v2, wall ns plain
     * and recorded, the writer thread's CPU ns, over the steady-state window the CPU ns and
     * bytes the recording added, and the repetitions of the measurement (the others are their
     * means); then the two files' sizes, body updates, message payload bytes
     * and the window's length in updates.
     */
    private record Figures(long[] medians, long v1Bytes, long v2Bytes, long bodyUpdates, long messageBytes,
            long window) {
        static final int COUNT = 11;
        static final int REPLAY_1 = 3;
        static final int REPLAY_2 = 4;
        static final int REPETITIONS = 10;

        long plain() {
            return medians[0];
        }

        long recorded() {
            return medians[1];
        }

        long allocated() {
            return medians[2];
        }

        long replay1() {
            return medians[3];
        }

        long replay2() {
            return medians[4];
        }

        long plainWall() {
            return medians[5];
        }

        long recordedWall() {
            return medians[6];
        }

        long writer() {
            return medians[7];
        }

        long steadyCpu() {
            return medians[8];
        }

        long steadyAlloc() {
            return medians[9];
        }

        long repetitions() {
            return medians[REPETITIONS];
        }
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
