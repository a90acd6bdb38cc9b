package spacetow.trace;

import java.util.Arrays;

/**
 * One body in one {@code /state} message: id, role ("ship", "payload", "debris #2", or a scene
 * body's name), engine type and the six values of {@link BodyField}, in that order.
 */
public record BodyRow(int id, String role, String type, double[] values) {
    public BodyRow {
        if (values.length != BodyField.values().length) {
            throw new IllegalArgumentException("a body row has " + BodyField.values().length + " values but got "
                    + values.length);
        }
        values = values.clone();
    }

    public double value(BodyField field) {
        return values[field.ordinal()];
    }

    /** "7 (ship)". */
    public String label() {
        return id + " (" + role + ")";
    }

    @Override
    public boolean equals(Object other) {
        if (!(other instanceof BodyRow r) || id != r.id || !role.equals(r.role) || !type.equals(r.type)) {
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
        return id * 31 + Arrays.hashCode(values);
    }

    @Override
    public String toString() {
        return "BodyRow[" + label() + ", " + type + ", " + Arrays.toString(values) + "]";
    }
}
