package spacetow.bench;

import crappy.world.World;

/**
 * A run of a reference scene with a closed-form answer: a world advanced for a fixed simulated
 * time, observed after every update. Subclasses build the world and say what they measure; this
 * class stops the run at the first blow-up and turns it into an unstable outcome.
 */
abstract class ClosedFormTrial implements Trial {
    final World world;
    private final int total;
    private int done;
    private boolean blownUp;

    ClosedFormTrial(World world, double seconds) {
        this.world = world;
        this.total = (int) Math.round(seconds / world.config().deltaT());
    }

    @Override
    public final boolean step() {
        world.update();
        done++;
        if (!Trial.sane(world)) {
            blownUp = true;
            return false;
        }
        observe(world.time());
        return done < total;
    }

    @Override
    public final int updates() {
        return done;
    }

    @Override
    public final double deltaT() {
        return world.config().deltaT();
    }

    /** Reads the world after an update that ended at simulated time {@code t}. */
    abstract void observe(double t);

    /** The primary error, after the last update. */
    abstract double error();

    /** Largest relative energy drift; NaN where the exact answer does not conserve energy. */
    double energyDrift() {
        return Double.NaN;
    }

    /** Deepest overlap seen (m); NaN for scenes without contact. */
    double penetration() {
        return Double.NaN;
    }

    @Override
    public final Outcome outcome() {
        if (blownUp) {
            return new Outcome(Double.POSITIVE_INFINITY, Double.POSITIVE_INFINITY, penetration(), false, "blew up");
        }
        double pen = penetration();
        boolean bounded = Double.isNaN(pen) || pen <= PENETRATION_BOUND;
        return new Outcome(error(), energyDrift(), pen, bounded, bounded ? "" : "deep penetration");
    }

    static double square(double v) {
        return v * v;
    }
}
