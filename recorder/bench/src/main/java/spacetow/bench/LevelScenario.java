package spacetow.bench;

import crappy.dynamics.BodyView;
import crappy.world.WorldConfig;
import java.util.List;
import spacetow.game.GameSession;
import spacetow.game.Phase;
import spacetow.input.InputScript;
import spacetow.level.LevelDef;
import spacetow.level.EngineDefs;

/**
 * A SpaceTow level played by its completing script, judged against a high-resolution reference run
 * of the same script: 8× the level's own iterations and 8× its sub-steps, same integrator. Error:
 * the divergence, the largest distance between the ship's (and the payload's) centre of mass in the
 * run and in the reference at the end of the same update, over the updates where both runs have
 * that body. The note says whether the script still completes the level at this setting.
 *
 * <p>Levels run at the default contact settings only: the game builds a level's world from its
 * {@code WorldDef}, which names integrator, iterations and sub-steps but no contact settings. The
 * reference therefore has the default contact settings too, as it always had.
 */
final class LevelScenario implements Scenario {
    private final LevelDef level;
    private final InputScript script;
    private final int updates;
    private double[] reference;

    /** {@code updates}: how much of the script to play (all of it for the study, a prefix for quick runs). */
    LevelScenario(LevelDef level, InputScript script, int updates) {
        this.level = level;
        this.script = script;
        this.updates = Math.min(updates, script.size());
    }

    @Override
    public String name() {
        return level.id();
    }

    @Override
    public String errorKind() {
        return "divergence_m";
    }

    /** The level's own solver knobs (what the game plays at), contact settings included. */
    Setting ownSetting() {
        WorldConfig config = EngineDefs.worldConfig(level.scene().world());
        return new Setting(config.integrator(), config.iterations(), config.substeps(), config.contacts(), config.sleep());
    }

    /** The level with its world configured by {@code setting} (sleeping too); geometry, gravity and deltaT unchanged. */
    LevelDef at(Setting setting) {
        return level.withWorld(level.scene().world().withSolver(setting.integrator(), setting.iterations(),
                setting.substeps()).withContacts(setting.contacts()).withSleep(setting.sleep()));
    }

    /** Plays the reference once (it is not timed) and keeps its ship and payload tracks. */
    private double[] reference() {
        if (reference == null) {
            LevelTrial trial = new LevelTrial(at(ownSetting().refined()), true);
            while (trial.step()) {
                // the reference only records its tracks
            }
            reference = trial.track;
        }
        return reference;
    }

    /** A run that skips nothing, or skips unused stages (the engine's normal mode). */
    Trial start(Setting setting, boolean skipUnusedStages) {
        reference();
        LevelTrial trial = new LevelTrial(at(setting), skipUnusedStages);
        return trial;
    }

    @Override
    public Trial start(Setting setting) {
        return start(setting, true);
    }

    /** One playthrough; records (ship x, ship y, payload x, payload y) per update, NaN while absent. */
    private final class LevelTrial implements Trial {
        private final GameSession session;
        final double[] track = new double[4 * updates];
        private int done;
        private boolean blownUp;

        LevelTrial(LevelDef tuned, boolean skipUnusedStages) {
            session = new GameSession(List.of(tuned), 0, 1L);
            session.setStageSkipping(skipUnusedStages);
        }

        @Override
        public boolean step() {
            session.step(script.frame(done));
            record(session.ship(), 4 * done);
            record(session.payload(), 4 * done + 2);
            done++;
            if (!sane(4 * (done - 1))) {
                blownUp = true;
                return false;
            }
            return done < updates;
        }

        private void record(BodyView body, int at) {
            track[at] = body == null ? Double.NaN : body.centerOfMass().x();
            track[at + 1] = body == null ? Double.NaN : body.centerOfMass().y();
        }

        private boolean sane(int at) {
            for (int k = at; k < at + 4; k++) {
                if (Double.isInfinite(track[k]) || Math.abs(track[k]) > 1e6) {
                    return false;
                }
            }
            return true;
        }

        @Override
        public int updates() {
            return done;
        }

        @Override
        public double deltaT() {
            return level.scene().world().deltaT();
        }

        @Override
        public Outcome outcome() {
            if (blownUp) {
                return new Outcome(Double.POSITIVE_INFINITY, Double.NaN, Double.NaN, false, "blew up");
            }
            double[] ref = reference;
            double worst = 0.0;
            for (int u = 0; u < done; u++) {
                for (int k = 4 * u; k < 4 * u + 4; k += 2) {
                    double dx = track[k] - ref[k];
                    double dy = track[k + 1] - ref[k + 1];
                    double d = Math.sqrt(dx * dx + dy * dy);
                    if (!Double.isNaN(d)) {
                        worst = Math.max(worst, d);
                    }
                }
            }
            String note = session.phase() == Phase.COMPLETE ? "completes"
                    : done < script.size() ? "prefix" : "does not complete (" + session.phase().name().toLowerCase(java.util.Locale.ROOT) + ")";
            return new Outcome(worst, Double.NaN, Double.NaN, true, note);
        }
    }
}
