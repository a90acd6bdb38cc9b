package spacetow.level;

/**
 * The accuracy a scene states it needs over its run ({@code "accuracy"} in a scene file,
 * docs/scene-format.md): what {@code spacetow tune} holds a setting to against a high-accuracy
 * reference run. A bound that the file leaves out is {@link Double#POSITIVE_INFINITY}: anything meets it.
 *
 * @param position largest distance (scene units) between a moving body's origin in the run and in the reference run, over every update
 * @param energy largest difference of the total energy from the reference run's, over every update, relative to the reference run's largest kinetic energy
 */
public record AccuracyDef(double position, double energy) {
    /** Whether a run whose errors are {@code positionError} and {@code energyError} meets both bounds. */
    public boolean metBy(double positionError, double energyError) {
        return positionError <= position && energyError <= energy;
    }
}
