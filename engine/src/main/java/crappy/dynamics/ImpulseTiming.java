package crappy.dynamics;

/**
 * When a contact impulse starts to move the bodies it acts on. An iteration integrates first and
 * collides after, so the contacts it solves were found at the end of its own motion.
 */
public enum ImpulseTiming {
    /**
     * The default: an impulse changes velocities only, so it moves the bodies from the next
     * iteration on. A resting body sinks by its integrator's gravity drop every iteration and
     * position correction lifts it back out, which needs many iterations per update to stay small.
     */
    NEXT_ITERATION,
    /**
     * The impulse counts from the start of the iteration in which its contact was found: besides
     * its velocity change Δv from the velocity passes, each body is also moved by Δv·H·f (Δω·H·f
     * for the angle), where H is the iteration's length and f the fraction of a constant
     * acceleration's H² that the integrator turns into displacement
     * ({@link Integrator#constantAccelerationFraction}); a bounce (restitution) changes velocities
     * only. A resting contact's support then cancels the gravity drop exactly, so resting bodies
     * stay within the slop at one iteration per update; a speculative contact lets its bodies close
     * only what keeps them no deeper than the slop at the end of the next iteration
     * (docs/collision.md, "Impulse timing"). Tall stacks still need more passes or iterations.
     */
    THIS_ITERATION
}
