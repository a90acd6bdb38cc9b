package spacetow.bench;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.world.Preset;
import java.io.IOException;
import java.io.PrintWriter;
import java.lang.management.ManagementFactory;
import java.lang.management.ThreadMXBean;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.Comparator;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Set;
import java.util.function.LongConsumer;
import spacetow.input.InputScript;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;

/**
 * The speed-versus-accuracy study ({@code spacetow bench accuracy}): every scene at every point of a
 * grid over integrator × iterations per update × sub-steps per iteration (simulated time per update
 * fixed at each scene's deltaT) at the default contact settings, a smaller grid with same-iteration
 * impulses and more contact passes, pass-count variations at one RK4 iteration, plus the presets,
 * plus the levels with stage skipping off. Levels run only the points with default contact settings
 * ({@link LevelScenario}).
 *
 * <p>Cost is CPU time of the simulating thread (so other work on the machine inflates it less than
 * wall time would), per simulated second, all in this JVM: for a reference scene the median of
 * {@link #TIMED_ROUNDS} rounds that each time every setting once, after an untimed round; for a
 * level one run. Every run of a point is the same deterministic computation, so the error is that
 * of any run.
 */
public final class AccuracyStudy {
    static final int[] FULL_ITERATIONS = {1, 2, 5, 10, 25, 50, 100, 200};
    static final int[] FULL_SUBSTEPS = {1, 2, 4};
    static final int[] QUICK_ITERATIONS = {2, 20};
    static final int[] QUICK_SUBSTEPS = {1, 2};
    /**
     * Same-iteration impulses need few iterations, but their contact errors keep falling as the
     * square of the iteration length (the stack's top box: 3.8 mm at one, 5.4 µm at 25), so the grid
     * goes on to 25, where the most accurate preset sits.
     */
    static final int[] THIS_ITERATION_ITERATIONS = {1, 2, 5, 10, 25};
    static final int[] THIS_ITERATION_SUBSTEPS = {1, 2, 3, 4};
    /** The contact settings of the same-iteration grid: enough passes to keep a 20-row pyramid standing at one iteration. */
    static final ContactSettings THIS_ITERATION_CONTACTS = new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION);
    static final int[] VELOCITY_PASSES = {4, 6, 8, 12};
    static final int[] POSITION_PASSES = {2, 3, 6};
    /** Sub-steps of the RK4 one-iteration points at which the pass counts vary, under both timings. */
    static final int[] PASS_STUDY_SUBSTEPS = {1, 3, 4};
    /**
     * The soft step's part ({@link SoftStep}): one iteration per update, as Box2D v3 runs, its
     * sub-steps against the biased passes per sub-step, relax on; 3 position passes for joints.
     */
    static final int[] SOFT_SUBSTEPS = {2, 4, 8};
    static final int[] SOFT_VELOCITY_PASSES = {1, 2};
    static final int SOFT_POSITION_PASSES = 3;
    /** Timed rounds over a reference scene's settings in a full run (a quick run times one). */
    static final int TIMED_ROUNDS = 5;
    /** A timed sample of a reference scene repeats its run until it has taken this much CPU time (ns). */
    static final double MIN_SAMPLE_NANOS = 2e6;
    /** Updates of each level's script in a quick run (full runs play whole scripts). */
    static final int QUICK_LEVEL_UPDATES = 300;

    private final boolean quick;
    private final Path repoRoot;
    private final PrintWriter progress;
    private final LongConsumer stepsDone;
    private final ThreadMXBean threads = ManagementFactory.getThreadMXBean();

    /** Results of a study: every point, and the stage-skipping table. */
    record Results(boolean quick, List<StudyPoint> points, List<StageCost> stages) {
    }

    /**
     * Runs the study and writes its files into {@code outDir}, replacing an earlier study's files
     * only when {@code replace} is set; progress lines go to {@code progress}. Returns the files written.
     */
    public static List<Path> generate(boolean quick, Path repoRoot, Path outDir, boolean replace, PrintWriter progress)
            throws IOException {
        return generate(quick, repoRoot, outDir, replace, progress, done -> {
        });
    }

    /** As above; {@code stepsDone} hears how many of the {@link #steps} are done after each (display only). */
    public static List<Path> generate(boolean quick, Path repoRoot, Path outDir, boolean replace, PrintWriter progress,
            LongConsumer stepsDone) throws IOException {
        AccuracyStudy study = new AccuracyStudy(quick, repoRoot, progress, stepsDone);
        List<String> scenes = new ArrayList<>(referenceScenes().stream().map(Scenario::name).toList());
        scenes.addAll(study.levels().stream().map(LevelScenario::name).toList());
        // Claimed before the study runs: a file that cannot be written is refused before the minutes of work.
        try (ReportFiles.Claimed claimed = ReportFiles.claim(outDir, replace, StudyReport.fileNames(scenes))) {
            return new StudyReport(study.run()).writeTo(claimed);
        }
    }

    /** The steps of a study, for a progress total: every scene measured, then each level's stage costs. */
    public static long steps(boolean quick) {
        int levels = quick ? 1 : LevelCatalog.shipped().size();
        return referenceScenes().size() + 2L * levels;
    }

    AccuracyStudy(boolean quick, Path repoRoot, PrintWriter progress) {
        this(quick, repoRoot, progress, done -> {
        });
    }

    private AccuracyStudy(boolean quick, Path repoRoot, PrintWriter progress, LongConsumer stepsDone) {
        this.quick = quick;
        this.repoRoot = repoRoot;
        this.progress = progress;
        this.stepsDone = stepsDone;
    }

    /** The closed-form reference scenes, in table order. */
    static List<Scenario> referenceScenes() {
        return List.of(BallisticScene.freeFall(), BallisticScene.projectile(), SpringScene.undamped(),
                SpringScene.damped(), new PendulumScene(), new BounceScene(), InclineScene.sliding(),
                InclineScene.rolling(), new StackScene());
    }

    /** The levels with their completing scripts (a prefix of each in quick runs; quick plays level 1 only). */
    List<LevelScenario> levels() throws IOException {
        LevelCatalog catalog = LevelCatalog.shipped();
        List<LevelScenario> levels = new ArrayList<>();
        int count = quick ? 1 : catalog.size();
        for (int i = 0; i < count; i++) {
            LevelDef level = catalog.level(i);
            Path file = repoRoot.resolve("fixtures").resolve("inputs").resolve(level.id() + "-complete.txt");
            InputScript script = InputScript.read(file);
            levels.add(new LevelScenario(level, script, quick ? QUICK_LEVEL_UPDATES : script.size()));
        }
        return levels;
    }

    /**
     * The grid at the default contact settings, then the same-iteration grid, then the pass-count
     * variations, then the soft step's part, then any preset not on them, then the engine's
     * built-in defaults if not on them, then every preset with sleeping on ({@link SleepSettings#ON}).
     * A quick run has a small default grid, one same-iteration point per integrator, one soft-step
     * point (4 sub-steps, 1 pass) and only the fast preset with sleeping.
     */
    List<Setting> settings() {
        return settings(quick);
    }

    /** The study's settings, in the order above; {@code quick} for the small grid. */
    static List<Setting> settings(boolean quick) {
        Set<Setting> all = new LinkedHashSet<>();
        addGrid(all, quick ? QUICK_ITERATIONS : FULL_ITERATIONS, quick ? QUICK_SUBSTEPS : FULL_SUBSTEPS,
                ContactSettings.DEFAULT);
        if (quick) {
            addGrid(all, new int[] {1}, new int[] {1}, THIS_ITERATION_CONTACTS);
            addSoftStep(all, new int[] {4}, new int[] {1});
        } else {
            addGrid(all, THIS_ITERATION_ITERATIONS, THIS_ITERATION_SUBSTEPS, THIS_ITERATION_CONTACTS);
            addPassVariations(all);
            addSoftStep(all, SOFT_SUBSTEPS, SOFT_VELOCITY_PASSES);
        }
        for (Preset preset : Preset.values()) {
            all.add(Setting.of(preset));
        }
        all.add(StudyTables.ENGINE_DEFAULTS);
        for (Preset preset : quick ? new Preset[] {Preset.FAST} : Preset.values()) {
            all.add(Setting.of(preset).withSleep(SleepSettings.ON));
        }
        return List.copyOf(all);
    }

    private static void addGrid(Set<Setting> all, int[] iterationCounts, int[] substepCounts, ContactSettings contacts) {
        for (Integrator integrator : Integrator.values()) {
            for (int iterations : iterationCounts) {
                for (int substeps : substepCounts) {
                    all.add(new Setting(integrator, iterations, substeps, contacts));
                }
            }
        }
    }

    /** The soft step at one iteration: every sub-step count × biased passes per sub-step, relax on. */
    private static void addSoftStep(Set<Setting> all, int[] substepCounts, int[] passCounts) {
        for (int substeps : substepCounts) {
            for (int passes : passCounts) {
                all.add(new Setting(Integrator.SEMI_IMPLICIT_EULER, 1, substeps,
                        new ContactSettings(passes, SOFT_POSITION_PASSES, ImpulseTiming.NEXT_ITERATION, SoftStep.ON)));
            }
        }
    }

    /** RK4 at one iteration: every velocity × position pass count, under both impulse timings. */
    private static void addPassVariations(Set<Setting> all) {
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            for (int substeps : PASS_STUDY_SUBSTEPS) {
                for (int velocity : VELOCITY_PASSES) {
                    for (int position : POSITION_PASSES) {
                        all.add(new Setting(Integrator.RK4, 1, substeps, new ContactSettings(velocity, position, timing)));
                    }
                }
            }
        }
    }

    Results run() throws IOException {
        List<Scenario> scenes = new ArrayList<>(referenceScenes());
        List<LevelScenario> levels = levels();
        scenes.addAll(levels);
        List<Setting> settings = settings();
        List<StudyPoint> points = new ArrayList<>();
        long done = 0;
        for (Scenario scene : scenes) {
            List<StudyPoint> ofScene = scene instanceof LevelScenario ? measureOnce(scene, settings)
                    : measureInRounds(scene, settings);
            points.addAll(markFrontier(ofScene));
            progress.printf(Locale.ROOT, "%-16s %d settings measured%n", scene.name(), ofScene.size());
            progress.flush();
            stepsDone.accept(++done);
        }
        List<StageCost> stages = new ArrayList<>();
        for (LevelScenario level : levels) {
            stages.add(stageCost(level, quick ? 1 : 3));
            stepsDone.accept(++done);
        }
        return new Results(quick, points, stages);
    }

    /**
     * A reference scene at every setting, in rounds: one untimed round over all the settings, then
     * {@link #TIMED_ROUNDS} timed rounds, each timing every setting once; a point's cost is the
     * median of its rounds. Interleaving means a passing disturbance (the compiler recompiling after
     * a new code path, other work on the machine) lands in one round of many points rather than in
     * every run of one point, where the median could not remove it. Each timed sample repeats the
     * run until it has taken {@link #MIN_SAMPLE_NANOS}, so the shortest runs are not timed alone.
     */
    private List<StudyPoint> measureInRounds(Scenario scene, List<Setting> settings) {
        int rounds = quick ? 1 : TIMED_ROUNDS;
        double minimum = quick ? 0.0 : MIN_SAMPLE_NANOS;
        double[][] costs = new double[settings.size()][rounds];
        Outcome[] outcomes = new Outcome[settings.size()];
        for (int round = -1; round < rounds; round++) {
            for (int i = 0; i < settings.size(); i++) {
                Trial first = scene.start(settings.get(i));
                double cost = sample(scene, settings.get(i), first, minimum);
                if (round >= 0) {
                    costs[i][round] = cost;
                    outcomes[i] = first.outcome();
                }
            }
        }
        List<StudyPoint> out = new ArrayList<>();
        for (int i = 0; i < settings.size(); i++) {
            out.add(new StudyPoint(scene.name(), scene.errorKind(), settings.get(i), median(costs[i]), outcomes[i], false));
        }
        return out;
    }

    /** Runs {@code first}, then fresh trials until {@code minimum} CPU ns are spent; returns ns per simulated second. */
    private double sample(Scenario scene, Setting setting, Trial first, double minimum) {
        double nanos = runOnce(first) * first.updates() * first.deltaT();
        double simulated = first.updates() * first.deltaT();
        while (nanos < minimum) {
            Trial trial = scene.start(setting);
            nanos += runOnce(trial) * trial.updates() * trial.deltaT();
            simulated += trial.updates() * trial.deltaT();
        }
        return nanos / simulated;
    }

    /** A level at every setting, one timed run each without warm-up: a level's run is long. */
    private List<StudyPoint> measureOnce(Scenario scene, List<Setting> settings) {
        List<StudyPoint> out = new ArrayList<>();
        for (Setting setting : settings) {
            Trial trial = scene.start(setting);
            double cost = runOnce(trial);
            out.add(new StudyPoint(scene.name(), scene.errorKind(), setting, cost, trial.outcome(), false));
        }
        return out;
    }

    /** Runs a trial to its end; returns CPU ns per simulated second. */
    private double runOnce(Trial trial) {
        long start = threads.getCurrentThreadCpuTime(); // determinism-exempt: benchmark timing
        while (trial.step()) {
            // the trial observes itself after every update
        }
        long elapsed = threads.getCurrentThreadCpuTime() - start; // determinism-exempt: benchmark timing
        return elapsed / (trial.updates() * trial.deltaT());
    }

    private StageCost stageCost(LevelScenario level, int timed) {
        Setting setting = level.ownSetting();
        double[] skipped = new double[timed];
        double[] full = new double[timed];
        boolean identical = true;
        for (int r = 0; r < timed; r++) {
            Trial on = level.start(setting, true);
            skipped[r] = runOnce(on);
            Trial off = level.start(setting, false);
            full[r] = runOnce(off);
            identical &= sameBits(on.outcome(), off.outcome());
        }
        progress.printf(Locale.ROOT, "%-16s stage skipping measured%n", level.name());
        progress.flush();
        return new StageCost(level.name(), setting, median(skipped), median(full), identical);
    }

    private static boolean sameBits(Outcome a, Outcome b) {
        return Double.doubleToRawLongBits(a.error()) == Double.doubleToRawLongBits(b.error())
                && a.note().equals(b.note());
    }

    static double median(double[] values) {
        double[] sorted = values.clone();
        Arrays.sort(sorted);
        int n = sorted.length;
        return n % 2 == 1 ? sorted[n / 2] : 0.5 * (sorted[n / 2 - 1] + sorted[n / 2]);
    }

    /** Marks the Pareto frontier of one scene's points: stable, and strictly better than every cheaper stable point. */
    static List<StudyPoint> markFrontier(List<StudyPoint> points) {
        List<StudyPoint> byCost = new ArrayList<>(points);
        byCost.sort(Comparator.comparingDouble(StudyPoint::nsPerSimSecond));
        double best = Double.POSITIVE_INFINITY;
        Set<StudyPoint> frontier = new LinkedHashSet<>();
        for (StudyPoint p : byCost) {
            double e = p.outcome().error();
            if (p.outcome().stable() && Double.isFinite(e) && e < best) {
                best = e;
                frontier.add(p);
            }
        }
        List<StudyPoint> marked = new ArrayList<>();
        for (StudyPoint p : points) {
            marked.add(p.withFrontier(frontier.contains(p)));
        }
        return marked;
    }
}
