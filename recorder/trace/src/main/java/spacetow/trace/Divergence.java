package spacetow.trace;

/**
 * The first difference between a trace and its re-simulation.
 *
 * @param update the update (1 = after the first) whose recorded state, events or keyframe differ
 * @param body "7 (ship)", or "" when no single body is at fault
 * @param field the field that differs: a {@link BodyField} key, "hash", "body", "event" or "keyframe"
 * @param expected what the trace holds
 * @param actual what the re-simulation produced
 */
public record Divergence(long update, String body, String field, String expected, String actual) {
    /** "first divergence at update 318, body 7 (ship), field vx: expected 0x3fb9... (0.1), got 0x3fb9... (...)". */
    public String describe() {
        return "first divergence at update " + update + (body.isEmpty() ? "" : ", body " + body) + ", field " + field
                + ": expected " + expected + ", got " + actual;
    }
}
