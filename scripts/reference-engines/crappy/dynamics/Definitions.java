package crappy.dynamics;

/**
 * A body's creation definition (its {@link BodyDef}: shape, type, initial pose and motion, density
 * and material), read through the package-private {@code Body.def()}. The reference-engine
 * converters build their bodies from these, so they start from exactly the scene's initial state.
 * This class lives on the comparison script's own classpath, not in the engine.
 */
public final class Definitions {
    private Definitions() {
    }

    /** The definition {@code body} was created from. */
    public static BodyDef of(Body body) {
        return body.def();
    }
}
