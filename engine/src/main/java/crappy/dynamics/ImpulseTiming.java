package crappy.dynamics;

/**
 * When a contact impulse starts to move the bodies it acts on. An iteration integrates first and
 * collides after, so the contacts it solves were found at the end of its own motion.
 */
public enum ImpulseTiming {
    /**
     * The seed's order: an impulse changes velocities only, so it moves the bodies from the next
     * iteration on. A resting body sinks by its integrator's gravity drop every iteration and
     * position correction lifts it back out, which needs many iterations per update to stay small.
     */
    NEXT_ITERATION,
    /**
     * The impulse counts from the start of the iteration in which its contact was found: besides
     * its velocity change Δv, each body is also moved by Δv·H·f (Δω·H·f for the angle), where H is
     * the iteration's length and f the fraction of a constant acceleration's H² that the integrator
     * turns into displacement ({@link Integrator#constantAccelerationFraction}). A resting contact's
     * support then cancels the gravity drop exactly, and a speculative contact lets its bodies close
     * only the gap they would end the iteration with; stacks stand at one iteration per update.
     */
    THIS_ITERATION
}
