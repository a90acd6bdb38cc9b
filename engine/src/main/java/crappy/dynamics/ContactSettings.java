package crappy.dynamics;

/**
 * The contact solver's knobs, per iteration: how many sequential-impulse velocity passes and
 * position-correction passes it makes over the iteration's contacts, and when its impulses start
 * moving bodies. The defaults (4, 2, {@link ImpulseTiming#NEXT_ITERATION}) are the engine's from
 * the start, so worlds that do not ask for other settings keep their state hashes.
 *
 * @param velocityPasses velocity passes per iteration, >= 1
 * @param positionPasses position-correction passes per iteration, >= 0
 * @param timing when impulses move the bodies
 */
public record ContactSettings(int velocityPasses, int positionPasses, ImpulseTiming timing) {
    public static final int DEFAULT_VELOCITY_PASSES = 4;
    public static final int DEFAULT_POSITION_PASSES = 2;
    /** 4 velocity passes, 2 position passes, impulses move bodies from the next iteration. */
    public static final ContactSettings DEFAULT =
            new ContactSettings(DEFAULT_VELOCITY_PASSES, DEFAULT_POSITION_PASSES, ImpulseTiming.NEXT_ITERATION);

    public ContactSettings {
        if (velocityPasses < 1) {
            throw new IllegalArgumentException("contact velocityPasses must be >= 1 but was " + velocityPasses);
        }
        if (positionPasses < 0) {
            throw new IllegalArgumentException("contact positionPasses must be >= 0 but was " + positionPasses);
        }
        if (timing == null) {
            throw new IllegalArgumentException("contact timing must not be null");
        }
    }

    public boolean isDefault() {
        return equals(DEFAULT);
    }
}
