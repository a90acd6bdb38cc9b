package spacetow.bench;

import crappy.dynamics.Body;
import crappy.world.World;

/** One run of a study scene: advance it update by update, then read what it measured. */
interface Trial {
    /** A speed (m/s) no reference scene comes near: beyond it the run has blown up. */
    double BLOW_UP_SPEED = 1e3;
    /** Deepest overlap (m) a stable contact scene may show; its bodies are 0.25 m or larger. */
    double PENETRATION_BOUND = 0.05;

    /** Simulates one update and observes it; false when the run is over (finished or blown up). */
    boolean step();

    /** Updates simulated so far. */
    int updates();

    /** Simulated seconds per update. */
    double deltaT();

    /** The measurement, once {@link #step()} has returned false. */
    Outcome outcome();

    /** True when every body of {@code world} has a finite state and a speed below {@link #BLOW_UP_SPEED}. */
    static boolean sane(World world) {
        for (Body b : world.bodies()) {
            double vx = b.velocityX();
            double vy = b.velocityY();
            if (!Double.isFinite(b.positionX() + b.positionY() + b.angle() + b.angularVelocity())
                    || !(vx * vx + vy * vy < BLOW_UP_SPEED * BLOW_UP_SPEED)) {
                return false;
            }
        }
        return true;
    }
}
