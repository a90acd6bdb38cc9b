package spacetow.trace;

/** The values of a {@code /contacts} point, in the order of contacts.proto, with the names reports use. */
public enum ContactField {
    X("x"), Y("y"), NORMAL_X("normalX"), NORMAL_Y("normalY"), SEPARATION("separation"),
    NORMAL_IMPULSE("normalImpulse"), TANGENT_IMPULSE("tangentImpulse");

    private final String key;

    ContactField(String key) {
        this.key = key;
    }

    /** The value's name in reports. */
    public String key() {
        return key;
    }
}
