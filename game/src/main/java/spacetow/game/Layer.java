package spacetow.game;

/**
 * The collision layers of SpaceTow (docs/game-rules.md): each body carries its
 * layer's bit as its tags and may only touch the layers in its {@link #canCollideWith()} mask.
 *
 * <pre>
 *              ship  payload  walls  finish  debris
 * ship          -      x       x       -       -
 * payload       x      -       x       x       -
 * walls         x      x       -       -       x
 * finish line   -      x       -       -       -
 * debris        -      -       x       -       x
 * </pre>
 *
 * The table is symmetric, so it does not matter whether the engine asks one body or both.
 * Debris is cosmetic: it never touches the ship or the payload, on purpose.
 */
public enum Layer {
    SHIP, PAYLOAD, WALLS, FINISH_LINE, DEBRIS;

    /** This layer's single bit, used as a body's tags. */
    public int tag() {
        return 1 << ordinal();
    }

    /** The bits of every layer bodies on this layer may collide with. */
    public int canCollideWith() {
        return switch (this) {
            case SHIP -> WALLS.tag() | PAYLOAD.tag();
            case PAYLOAD -> SHIP.tag() | WALLS.tag() | FINISH_LINE.tag();
            case WALLS -> SHIP.tag() | PAYLOAD.tag() | DEBRIS.tag();
            case FINISH_LINE -> PAYLOAD.tag();
            case DEBRIS -> DEBRIS.tag() | WALLS.tag();
        };
    }

    /** True when bodies on this layer may touch bodies on {@code other}. */
    public boolean touches(Layer other) {
        return (canCollideWith() & other.tag()) != 0;
    }

    /** The layer whose bit is set in {@code tags} (the lowest one), or null when none is. */
    public static Layer ofTags(int tags) {
        for (Layer layer : values()) {
            if ((tags & layer.tag()) != 0) {
                return layer;
            }
        }
        return null;
    }
}
