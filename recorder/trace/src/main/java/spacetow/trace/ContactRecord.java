package spacetow.trace;

import java.util.Arrays;

/**
 * One point of a {@code /contacts} message: its two bodies (A the lower id), with their roles as
 * {@code /state} names them, and the values of {@link ContactField}, in that order.
 */
public record ContactRecord(int bodyA, String roleA, int bodyB, String roleB, double[] values) {
    public ContactRecord {
        if (values.length != ContactField.values().length) {
            throw new IllegalArgumentException("a contact point has " + ContactField.values().length
                    + " values but got " + values.length);
        }
        values = values.clone();
    }

    public double value(ContactField field) {
        return values[field.ordinal()];
    }

    /** "0 (scene #0) - 1 (ship)". */
    public String bodies() {
        return bodyA + " (" + roleA + ") - " + bodyB + " (" + roleB + ")";
    }

    @Override
    public boolean equals(Object other) {
        if (!(other instanceof ContactRecord r) || bodyA != r.bodyA || bodyB != r.bodyB || !roleA.equals(r.roleA)
                || !roleB.equals(r.roleB)) {
            return false;
        }
        for (int i = 0; i < values.length; i++) {
            if (Double.doubleToRawLongBits(values[i]) != Double.doubleToRawLongBits(r.values[i])) {
                return false;
            }
        }
        return true;
    }

    @Override
    public int hashCode() {
        return (bodyA * 31 + bodyB) * 31 + Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        return "ContactRecord[" + bodies() + ", " + Arrays.toString(values) + "]";
    }
}
