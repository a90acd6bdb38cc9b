package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import java.io.IOException;
import java.util.ArrayList;
import java.util.List;
import spacetow.game.CameraTarget;
import spacetow.game.Phase;
import spacetow.game.SessionState;
import spacetow.input.InputFrame;

/**
 * A game session's own state ({@link SessionState}) as the {@code session} object of a
 * {@code /keyframes} message, and back. Like the rest of a keyframe, doubles are written as raw
 * bits only; ids of absent bodies or rope are JSON null; enumerations are lowercase names.
 */
final class SessionCodec {
    /** The spawning update of each debris piece; keyframes written before debris had a lifetime lack it. */
    static final String DEBRIS_BORN = "debrisBorn";

    private SessionCodec() {
    }

    /** Writes {@code s} as one JSON object, through its typed message ({@link KeyframeSessionProto}). */
    static void write(JsonGenerator g, SessionState s) throws IOException {
        KeyframeSessionProto.writeJson(g, KeyframeSessionProto.of(s));
    }

    /** The state a {@code session} object describes; {@code where} names it in errors. */
    static SessionState read(JsonNode s, String where) {
        List<Integer> debris = new ArrayList<>();
        for (JsonNode id : array(s, "debrisIds", where)) {
            if (!id.canConvertToInt() || !id.isIntegralNumber()) {
                throw new TraceFormatException(where + ".debrisIds[" + debris.size() + "] must be an integer but was " + id);
            }
            debris.add(id.asInt());
        }
        List<Integer> born = new ArrayList<>();
        if (s.has(DEBRIS_BORN)) {
            for (JsonNode update : array(s, DEBRIS_BORN, where)) {
                if (!update.canConvertToInt() || !update.isIntegralNumber()) {
                    throw new TraceFormatException(where + "." + DEBRIS_BORN + "[" + born.size()
                            + "] must be an integer but was " + update);
                }
                born.add(update.asInt());
            }
        } else {
            // Written before debris had a lifetime: count it from this keyframe, which no recording
            // of that time outlived by a lifetime (the default is longer than any of them).
            int update = (int) TraceJson.integer(s, "update", where);
            debris.forEach(id -> born.add(update));
        }
        List<String> interludes = new ArrayList<>();
        for (JsonNode id : array(s, "shownInterludes", where)) {
            if (!id.isTextual()) {
                throw new TraceFormatException(where + ".shownInterludes[" + interludes.size() + "] must be a string but was " + id);
            }
            interludes.add(id.asText());
        }
        JsonNode crash = s.get("crashSite");
        try {
            return new SessionState((int) TraceJson.integer(s, "update", where), (int) TraceJson.integer(s, "levelIndex", where),
                    TraceJson.named(Phase.class, s, "phase", where), id(s, "shipId", where), id(s, "payloadId", where), debris, born,
                    id(s, "ropeId", where), TraceJson.exact(s, "ropeLength", where), bool(s, "shipFrozen", where),
                    bool(s, "payloadFrozen", where),
                    crash == null || crash.isNull() ? null : TraceJson.point(crash, where + ".crashSite"),
                    (int) TraceJson.integer(s, "winUpdate", where), TraceJson.exact(s, "levelFuel", where),
                    TraceJson.exact(s, "totalFuel", where), interludes,
                    TraceJson.point(TraceJson.child(s, "cameraCenter", where), where + ".cameraCenter"),
                    TraceJson.named(CameraTarget.class, s, "cameraTarget", where),
                    InputFrame.ofBits((int) TraceJson.integer(s, "previousInput", where)));
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ": " + e.getMessage(), e);
        }
    }

    private static int id(JsonNode s, String name, String where) {
        JsonNode value = s.get(name);
        return value != null && value.isNull() ? SessionState.NONE : (int) TraceJson.integer(s, name, where);
    }

    private static boolean bool(JsonNode s, String name, String where) {
        JsonNode value = s.get(name);
        if (value == null || !value.isBoolean()) {
            throw new TraceFormatException(where + "." + name + " must be true or false but was "
                    + (value == null ? "missing" : value.toString()));
        }
        return value.asBoolean();
    }

    private static JsonNode array(JsonNode node, String name, String where) {
        JsonNode value = TraceJson.child(node, name, where);
        if (!value.isArray()) {
            throw new TraceFormatException(where + "." + name + " must be an array but was " + value.getNodeType());
        }
        return value;
    }
}
