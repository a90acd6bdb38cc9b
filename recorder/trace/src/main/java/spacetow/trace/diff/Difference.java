package spacetow.trace.diff;

/**
 * One difference between an expected and an actual trace.
 *
 * @param kind what differs (see {@link Kind})
 * @param update the update it is found at (1 = after the first); 0 for metadata
 * @param time simulated seconds at the end of that update ({@code update * deltaT})
 * @param body "7 (ship)", or "" when no single body is concerned
 * @param field a body field key ("vx"), "hash", a metadata key, "bits" (inputs) or a keyframe path
 * @param expected what the expected trace holds, for a person: a value's decimal text, an event's JSON
 * @param actual the same for the actual trace
 * @param expectedHex a value's raw bits as "0x" and 16 hex digits, or "" for non-values
 * @param actualHex the same for the actual value
 * @param error |actual - expected| for values (infinite when only one is NaN), otherwise NaN
 */
public record Difference(Kind kind, long update, double time, String body, String field, String expected,
        String actual, String expectedHex, String actualHex, double error) {

    /** The kinds of difference, in the order they are reported within one update. */
    public enum Kind {
        METADATA("metadata"), LENGTH("length"), INPUT("input"), BODY_APPEARED("bodyAppeared"),
        BODY_DISAPPEARED("bodyDisappeared"), BODY_CHANGED("bodyChanged"), VALUE("value"), HASH("hash"),
        EVENT_MISSING("eventMissing"), EVENT_EXTRA("eventExtra"), EVENT_CHANGED("eventChanged"), KEYFRAME("keyframe"),
        /** The first contact point that differs (traces recorded with contacts, exact mode); one at most. */
        CONTACT("contact");

        private final String key;

        Kind(String key) {
            this.key = key;
        }

        /** The kind's name in reports and JSON. */
        public String key() {
            return key;
        }
    }

    /** A difference that is not a single value: no hex, no error. */
    static Difference of(Kind kind, long update, double time, String body, String field, String expected, String actual) {
        return new Difference(kind, update, time, body, field, expected, actual, "", "", Double.NaN);
    }

    /** For a value (or a contact's value): how many doubles apart the two are (-1 for NaN, or for a difference that is not a value). */
    public long ulps() {
        if (expectedHex.isEmpty()) {
            return -1;
        }
        return Numbers.ulps(Double.longBitsToDouble(Long.parseUnsignedLong(expectedHex.substring(2), 16)),
                Double.longBitsToDouble(Long.parseUnsignedLong(actualHex.substring(2), 16)));
    }

    /** "update 318 (t = 6.36 s), body 1 (ship), field vx". */
    public String where() {
        StringBuilder sb = new StringBuilder();
        if (kind == Kind.METADATA) {
            sb.append("metadata");
        } else {
            sb.append("update ").append(update).append(" (t = ").append(Numbers.seconds(time)).append(')');
        }
        if (!body.isEmpty()) {
            sb.append(", body ").append(body);
        }
        if (!field.isEmpty()) {
            sb.append(", field ").append(field);
        }
        return sb.toString();
    }

    /** "value at update 318 (t = 6.360 s), body 1 (ship), field vx", the kind left out for values. */
    public String describeKindAndWhere() {
        return (kind == Kind.VALUE ? "" : kind.key() + " at ") + where();
    }

    /** One line: "update 318 (t = 6.36 s), body 1 (ship), field vx: expected 0.1 (0x3fb9...), got ... (0x...)". */
    public String describe() {
        return kind.key() + " at " + where() + ": expected " + side(expected, expectedHex) + ", got "
                + side(actual, actualHex);
    }

    private static String side(String text, String hex) {
        return hex.isEmpty() ? text : text + " (" + hex + ")";
    }
}
