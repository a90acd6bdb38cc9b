package spacetow.trace;

import crappy.world.BodySnapshot;

/**
 * The per-body values of a {@code /state} row, in the order the state hash feeds them, with the
 * names traces and divergence reports use.
 */
public enum BodyField {
    X("x"), Y("y"), ANGLE("angle"), VX("vx"), VY("vy"), ANGULAR_VELOCITY("angularVelocity");

    private final String key;

    BodyField(String key) {
        this.key = key;
    }

    /** The field's name in traces and reports. */
    public String key() {
        return key;
    }

    double of(BodySnapshot b) {
        return switch (this) {
            case X -> b.x();
            case Y -> b.y();
            case ANGLE -> b.angle();
            case VX -> b.vx();
            case VY -> b.vy();
            case ANGULAR_VELOCITY -> b.w();
        };
    }
}
