package crappy.dynamics;

/**
 * The contact solver's knobs, per iteration: how many sequential-impulse velocity passes and
 * position-correction passes it makes over the iteration's contacts, and when its impulses start
 * moving bodies. The defaults (4, 2, {@link ImpulseTiming#NEXT_ITERATION}) are the engine's from
 * the start, so worlds that do not ask for other settings keep their state hashes. With the soft
 * step on ({@link SoftStep}) the velocity passes are the biased passes of every sub-step, the
 * timing is not used, and neither are the position passes by the contacts (joints still use both
 * pass counts).
 *
 * @param velocityPasses velocity passes per iteration (per sub-step with the soft step), >= 1
 * @param positionPasses position-correction passes per iteration, >= 0
 * @param timing when impulses move the bodies
 * @param softStep whether contacts are solved inside the sub-steps, and its constants
 */
public record ContactSettings(int velocityPasses, int positionPasses, ImpulseTiming timing, SoftStep softStep) {
    public static final int DEFAULT_VELOCITY_PASSES = 4;
    public static final int DEFAULT_POSITION_PASSES = 2;
    /** 4 velocity passes, 2 position passes, impulses move bodies from the next iteration. */
    public static final ContactSettings DEFAULT =
            new ContactSettings(DEFAULT_VELOCITY_PASSES, DEFAULT_POSITION_PASSES, ImpulseTiming.NEXT_ITERATION);

    /** Settings with the soft step off ({@link SoftStep#OFF}). */
    public ContactSettings(int velocityPasses, int positionPasses, ImpulseTiming timing) {
        this(velocityPasses, positionPasses, timing, SoftStep.OFF);
    }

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
        if (softStep == null) {
            throw new IllegalArgumentException("contact softStep must not be null");
        }
    }

    public boolean isDefault() {
        return equals(DEFAULT);
    }

    /** Whether iterations solve their contacts inside their sub-steps ({@link SoftStep}). */
    public boolean soft() {
        return softStep.enabled();
    }

    public ContactSettings withVelocityPasses(int passes) {
        return new ContactSettings(passes, positionPasses, timing, softStep);
    }

    public ContactSettings withPositionPasses(int passes) {
        return new ContactSettings(velocityPasses, passes, timing, softStep);
    }

    public ContactSettings withTiming(ImpulseTiming newTiming) {
        return new ContactSettings(velocityPasses, positionPasses, newTiming, softStep);
    }

    public ContactSettings withSoftStep(SoftStep newSoftStep) {
        return new ContactSettings(velocityPasses, positionPasses, timing, newSoftStep);
    }
}
