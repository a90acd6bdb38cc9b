package spacetow.bench;

import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Optional;
import java.util.Set;
import java.util.function.IntConsumer;
import spacetow.level.AccuracyDef;
import spacetow.level.EngineDefs;
import spacetow.level.SceneDef;

/**
 * {@code spacetow tune}: the cheapest setting of the accuracy study's grid at which a scene meets
 * the accuracy its file states, judged against a high-accuracy reference run of the same scene.
 * Every grid point runs the scene once for its errors; the points that meet the accuracy are then
 * timed in {@code rounds} interleaved rounds (as the study times its points, so that a passing
 * disturbance lands in one sample of many points) and the cheapest median wins. Gravity, deltaT
 * and the scene's sleep settings are kept; the grid varies only the solver knobs.
 */
public final class SceneTuning {
    /**
     * The reference: finer than every grid point in iterations (twice the grid's 200), sub-steps
     * and contact passes, RK4, and impulses that move bodies in the iteration that finds them,
     * whose resting and sliding contacts converge fastest (docs/accuracy.md).
     */
    static final Setting REFERENCE = new Setting(Integrator.RK4, 400, 4,
            new ContactSettings(12, 6, ImpulseTiming.THIS_ITERATION));

    /** One grid point on the scene: its configuration, what it cost and what it got wrong. */
    public record Candidate(String label, WorldConfig config, double microsPerUpdate, double positionError,
            double energyError, boolean stable, boolean meets) {
    }

    /** The outcome: the reference's label, every grid point in grid order, and the cheapest that meets the accuracy. */
    public record Result(String reference, AccuracyDef accuracy, List<Candidate> candidates, Optional<Candidate> chosen) {
    }

    private SceneTuning() {
    }

    /** The solver settings {@code tune} chooses from: the study's full grid and presets, sleeping left to the scene. */
    static List<Setting> grid() {
        Set<Setting> knobs = new LinkedHashSet<>();
        for (Setting s : AccuracyStudy.settings(false)) {
            knobs.add(new Setting(s.integrator(), s.iterations(), s.substeps(), s.contacts()));
        }
        return List.copyOf(knobs);
    }

    /**
     * Tunes {@code scene}, which must state an accuracy, over {@code updates} updates;
     * {@code progress} hears how many grid points have run.
     */
    public static Result tune(SceneDef scene, int updates, int rounds, IntConsumer progress) {
        AccuracyDef accuracy = scene.accuracy().orElseThrow(() -> new IllegalArgumentException(
                "scene " + scene.name() + " states no accuracy"));
        WorldConfig base = EngineDefs.worldConfig(scene.world());
        SceneTrack reference = SceneTrack.run(scene, configOf(REFERENCE, base), updates);
        if (!reference.stable) {
            throw new IllegalArgumentException("the reference run (" + REFERENCE.label() + ") of scene " + scene.name()
                    + " blows up at update " + (reference.updates + 1) + ", expected a scene that stays finite");
        }
        List<Setting> grid = grid();
        List<Candidate> candidates = new ArrayList<>();
        for (int i = 0; i < grid.size(); i++) {
            candidates.add(measure(scene, grid.get(i), base, updates, reference, accuracy));
            progress.accept(i + 1);
        }
        List<Candidate> timed = timeMeeting(scene, candidates, updates, rounds);
        Optional<Candidate> chosen = timed.stream().filter(Candidate::meets)
                .min((a, b) -> Double.compare(a.microsPerUpdate(), b.microsPerUpdate()));
        return new Result(REFERENCE.label(), accuracy, timed, chosen);
    }

    static WorldConfig configOf(Setting setting, WorldConfig base) {
        return new WorldConfig(base.gravity(), base.deltaT(), setting.iterations(), setting.substeps(),
                setting.integrator(), setting.contacts(), base.sleep());
    }

    private static Candidate measure(SceneDef scene, Setting setting, WorldConfig base, int updates,
            SceneTrack reference, AccuracyDef accuracy) {
        WorldConfig config = configOf(setting, base);
        SceneTrack track = SceneTrack.run(scene, config, updates);
        double position = track.stable ? track.positionError(reference) : Double.POSITIVE_INFINITY;
        double energy = track.stable ? track.energyError(reference) : Double.POSITIVE_INFINITY;
        boolean meets = track.stable && accuracy.metBy(position, energy);
        return new Candidate(setting.label(), config, microsPerUpdate(track), position, energy, track.stable, meets);
    }

    /** The meeting candidates' costs replaced by the median of {@code rounds} interleaved timed runs. */
    private static List<Candidate> timeMeeting(SceneDef scene, List<Candidate> candidates, int updates, int rounds) {
        double[][] samples = new double[candidates.size()][rounds];
        for (int r = 0; r < rounds; r++) {
            for (int i = 0; i < candidates.size(); i++) {
                if (candidates.get(i).meets()) {
                    samples[i][r] = microsPerUpdate(SceneTrack.run(scene, candidates.get(i).config(), updates));
                }
            }
        }
        List<Candidate> out = new ArrayList<>();
        for (int i = 0; i < candidates.size(); i++) {
            Candidate c = candidates.get(i);
            out.add(c.meets() && rounds > 0 ? new Candidate(c.label(), c.config(), AccuracyStudy.median(samples[i]), c.positionError(),
                    c.energyError(), c.stable(), true) : c);
        }
        return out;
    }

    private static double microsPerUpdate(SceneTrack track) {
        return track.cpuNanos / 1000.0 / Math.max(1, track.updates);
    }
}
