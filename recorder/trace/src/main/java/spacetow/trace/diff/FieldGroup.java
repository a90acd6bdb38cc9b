package spacetow.trace.diff;

import spacetow.trace.BodyField;

/**
 * The groups a tolerance is given for: fields in one group share a unit and a scale, so one
 * absolute and one relative bound make sense for all of them.
 */
public enum FieldGroup {
    POSITION("position"), ANGLE("angle"), VELOCITY("velocity"), ANGULAR_VELOCITY("angularVelocity");

    private final String key;

    FieldGroup(String key) {
        this.key = key;
    }

    /** The group's name on the command line, in reports and in JSON. */
    public String key() {
        return key;
    }

    public static FieldGroup of(BodyField field) {
        return switch (field) {
            case X, Y -> POSITION;
            case ANGLE -> ANGLE;
            case VX, VY -> VELOCITY;
            case ANGULAR_VELOCITY -> ANGULAR_VELOCITY;
        };
    }

    /** The group named {@code key}, or an error listing the names. */
    public static FieldGroup named(String key) {
        for (FieldGroup group : values()) {
            if (group.key.equals(key)) {
                return group;
            }
        }
        throw new IllegalArgumentException("field group must be one of position, angle, velocity, angularVelocity"
                + " (or all) but was '" + key + "'");
    }
}
