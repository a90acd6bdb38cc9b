package spacetow.trace.diff;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import spacetow.trace.Trace;

/**
 * How one run ended, read from its events: the first thing a person asks of a changed trace.
 * The game keeps no score and has no fuel tank, so fuel is what the level used so far (the last
 * {@code fuel_used} total, or {@code level_complete}'s figure).
 *
 * @param status completed, crashed, lost or still running
 * @param update the update the status was reached at (the last update for a run still going)
 * @param time simulated seconds at that update
 * @param fuelUsed total thrust impulse of the current level at the end
 * @param crashes crash events over the run
 * @param respawns respawn events over the run
 * @param detail what ended it: "level1", "ship hit walls", "payload hit floor", or ""
 */
public record RunOutcome(Status status, long update, double time, double fuelUsed, int crashes, int respawns,
        String detail) {
    private static final ObjectMapper MAPPER = new ObjectMapper();

    /** The ways a run can stand at its end. */
    public enum Status {
        COMPLETED("completed"), CRASHED("crashed"), LOST("lost"), RUNNING("still running");

        private final String key;

        Status(String key) {
            this.key = key;
        }

        /** The status in reports and JSON. */
        public String key() {
            return key;
        }
    }

    /** How {@code trace} ended: its events walked in update order ({@link Walk}). */
    public static RunOutcome of(Trace trace) {
        Walk walk = new Walk(trace.run().config().deltaT());
        for (Map.Entry<Long, List<String>> e : trace.events().entrySet()) {
            walk.events(e.getKey(), e.getValue());
        }
        return walk.outcome(trace.updates());
    }

    /**
     * The outcome of a run told its events update by update, in update order: a ship crash is a
     * crash, a payload crash loses the level (and a ship crash after it does not make it a mere
     * crash), a respawn puts the run back to running, a completed level (or game) completes it, a
     * level started after that runs again. It keeps only the standing so far.
     */
    static final class Walk {
        private final double deltaT;
        private Status status = Status.RUNNING;
        private long at;
        private String detail = "";
        private double fuel;
        private int crashes;
        private int respawns;

        Walk(double deltaT) {
            this.deltaT = deltaT;
        }

        /** The events of update {@code update}, as their JSON text. */
        void events(long update, List<String> events) {
            for (String text : events) {
                event(update, parse(text));
            }
        }

        private void event(long update, JsonNode event) {
            switch (event.path("kind").asText()) {
                case "crash" -> {
                    crashes++;
                    boolean payload = event.path("what").asText().equals("payload");
                    if (payload || status != Status.LOST) {
                        status = payload ? Status.LOST : Status.CRASHED;
                        at = update;
                        detail = event.path("what").asText() + " hit " + event.path("hit").asText();
                    }
                }
                case "respawn" -> {
                    respawns++;
                    status = Status.RUNNING;
                }
                case "level_complete" -> {
                    status = Status.COMPLETED;
                    at = update;
                    detail = event.path("levelId").asText();
                    fuel = event.path("fuelUsed").asDouble();
                }
                case "game_complete" -> detail = detail.isEmpty() ? "game" : detail + ", game complete";
                case "level_started" -> {
                    if (status == Status.COMPLETED && update > at) {
                        status = Status.RUNNING;
                        fuel = 0.0;
                    }
                }
                case "fuel_used" -> fuel = event.path("total").asDouble();
                default -> {
                }
            }
        }

        /** How the run stands after its last update, {@code updates}. */
        RunOutcome outcome(long updates) {
            long end = status == Status.RUNNING ? updates : at;
            return new RunOutcome(status, end, end * deltaT, fuel, crashes, respawns,
                    status == Status.RUNNING ? "" : detail);
        }
    }

    /** "completed (level1) at update 1700 (t = 34.000 s), fuel used 12.300; 0 crashes, 0 respawns". */
    public String describe() {
        return status.key() + (detail.isEmpty() ? "" : " (" + detail + ")") + " at update " + update + " (t = "
                + Numbers.seconds(time) + "), fuel used " + String.format(Locale.ROOT, "%.3f", fuelUsed) + "; "
                + crashes + (crashes == 1 ? " crash, " : " crashes, ") + respawns
                + (respawns == 1 ? " respawn" : " respawns");
    }

    /** Whether two runs end the same way at the same update. */
    public boolean sameEnd(RunOutcome other) {
        return status == other.status && update == other.update && detail.equals(other.detail)
                && crashes == other.crashes && respawns == other.respawns;
    }

    static JsonNode parse(String event) {
        try {
            return MAPPER.readTree(event);
        } catch (JsonProcessingException e) {
            throw new IllegalStateException("a trace event is not JSON: " + event, e);
        }
    }
}
