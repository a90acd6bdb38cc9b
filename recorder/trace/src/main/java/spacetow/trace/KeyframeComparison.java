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
    private static final List<String> ANCHOR_FIELDS = List.of("anchorAxBits", "anchorAyBits", "anchorBxBits", "anchorByBits");

    private KeyframeComparison() {
    }

    /**
     * As {@link JsonPaths#firstDifference}, for a whole {@code /keyframes} message or its
     * {@code world} object, ignoring the anchors of points that are not anchored.
     */
    public static String firstDifference(String path, JsonNode expected, JsonNode actual) {
        return JsonPaths.firstDifference(path, meaningful(expected), meaningful(actual));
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
