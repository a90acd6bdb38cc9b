package spacetow.bench;

import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * One of the standard scenes used to compare 2D engines ({@code spacetow bench scene}): how to
 * build it, how many updates it runs, and the quality figure printed beside its cost. Public so
 * that a comparison with another engine (scripts/reference-engines) can build the same world and
 * measure it with the same probe; {@link SceneBenchmark#scene(String)} looks one up by name.
 */
public interface BenchScene {
    /**
     * Restitution of the falling and stacked bodies (rain, pyramid): none, the default of the
     * engines these scenes compare against, so a resting contact is never asked to bounce.
     */
    double STACKING_RESTITUTION = 0.0;

    /** The name the command line uses. */
    String name();

    /** The key of the quality figure in the printed line, e.g. {@code max_overlap}. */
    String qualityName();

    /** Updates one run simulates. */
    int updates();

    /** A fresh world holding the scene, simulated with {@code config}. */
    World build(WorldConfig config);

    /** A probe for the quality figure of a run of {@code world}; call it after every update. */
    QualityProbe probe(World world);
}
