package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import java.util.List;

/**
 * Where two keyframes first differ in a value that carries meaning. A contact point's friction
 * anchor ({@code anchorAxBits} .. {@code anchorByBits}) means something only while the point is
 * {@code anchored}: the solver never reads it otherwise, and the engine's warm-start cache keeps
 * whatever its reused storage last held there (a point that slid, or an anchor from an earlier
 * contact). A world restored from a keyframe has no such leftovers, so the anchor fields of a point
 * that is not anchored are left out of the comparison; everything else compares by its exact bits.
 */
public final class KeyframeComparison {
    private static final String HASH = "hash";
    private static final String STATE_HASH = "stateHash";
    private static final List<String> ANCHOR_FIELDS = List.of("anchorAxBits", "anchorAyBits", "anchorBxBits", "anchorByBits");

    private KeyframeComparison() {
    }

    /**
     * As {@link JsonPaths#firstDifference}, for a whole {@code /keyframes} message or its
     * {@code world} object, ignoring the anchors of points that are not anchored.
     */
    public static String firstDifference(String path, JsonNode expected, JsonNode actual) {
        return firstDifference(path, expected, actual, true);
    }

    /**
     * As above; without {@code hashes} the state hashes ({@code hash}, {@code world.stateHash})
     * are left out too, for keyframes whose hashes were made by different state-hash definitions
     * ({@link Trace#hashDefinition()}): the state itself still compares by its bits.
     */
    public static String firstDifference(String path, JsonNode expected, JsonNode actual, boolean hashes) {
        JsonNode e = meaningful(expected);
        JsonNode a = meaningful(actual);
        alignDebrisBorn(e, a);
        if (!hashes) {
            withoutHashes(e);
            withoutHashes(a);
        }
        return JsonPaths.firstDifference(path, e, a);
    }

    private static void withoutHashes(JsonNode keyframe) {
        if (keyframe instanceof ObjectNode message) {
            message.remove(HASH);
            JsonNode world = message.has("world") ? message.get("world") : message;
            if (world instanceof ObjectNode w) {
                w.remove(STATE_HASH);
            }
        }
    }

    /**
     * A keyframe written before debris had a lifetime has no {@code debrisBorn} in its session
     * (its pieces count as spawned at the keyframe when it is read); against one written now, the
     * field is left out of the other side too, so the rest still compares by its bits.
     */
    private static void alignDebrisBorn(JsonNode e, JsonNode a) {
        JsonNode es = session(e);
        JsonNode as = session(a);
        if (es == null || as == null || es.has(SessionCodec.DEBRIS_BORN) == as.has(SessionCodec.DEBRIS_BORN)) {
            return;
        }
        ((ObjectNode) es).remove(SessionCodec.DEBRIS_BORN);
        ((ObjectNode) as).remove(SessionCodec.DEBRIS_BORN);
    }

    /** The session object of a whole keyframe message, or the node itself when it is one; null otherwise. */
    private static JsonNode session(JsonNode node) {
        if (node == null || !node.isObject()) {
            return null;
        }
        JsonNode session = node.has("session") ? node.get("session") : node;
        return session.isObject() && session.has("debrisIds") ? session : null;
    }

    /** A copy of {@code keyframe} (message or world object) without the anchors of unanchored points. */
    static JsonNode meaningful(JsonNode keyframe) {
        if (keyframe == null || !keyframe.isObject()) {
            return keyframe;
        }
        JsonNode copy = keyframe.deepCopy();
        JsonNode world = copy.has("world") ? copy.get("world") : copy;
        JsonNode contacts = world.get("contacts");
        if (contacts == null || !contacts.isArray()) {
            return copy;
        }
        for (JsonNode point : contacts) {
            if (point.isObject() && !point.path("anchored").asBoolean()) {
                ((ObjectNode) point).remove(ANCHOR_FIELDS);
            }
        }
        return copy;
    }
}
