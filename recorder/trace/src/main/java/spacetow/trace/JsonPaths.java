package spacetow.trace;

import com.fasterxml.jackson.databind.JsonNode;
import java.util.Iterator;

/** Where two JSON trees first differ ("keyframe.world.bodies[2].vxBits") and what each holds there. */
public final class JsonPaths {
    private static final com.fasterxml.jackson.databind.ObjectMapper MAPPER = new com.fasterxml.jackson.databind.ObjectMapper();

    private JsonPaths() {
    }

    /** The path of the first differing value, depth first in the expected tree's field order, or null. */
    public static String firstDifference(String path, JsonNode e, JsonNode a) {
        if (e == null || a == null || e.getNodeType() != a.getNodeType()) {
            return e == null && a == null ? null : path;
        }
        if (e.isObject()) {
            for (Iterator<String> names = e.fieldNames(); names.hasNext(); ) {
                String name = names.next();
                String found = firstDifference(path + "." + name, e.get(name), a.get(name));
                if (found != null) {
                    return found;
                }
            }
            return e.size() == a.size() ? null : path;
        }
        if (e.isArray()) {
            for (int i = 0; i < Math.min(e.size(), a.size()); i++) {
                String found = firstDifference(path + "[" + i + "]", e.get(i), a.get(i));
                if (found != null) {
                    return found;
                }
            }
            return e.size() == a.size() ? null : path;
        }
        return e.equals(a) ? null : path;
    }

    /** The value at {@code path} (as made by {@link #firstDifference}) for a person. */
    public static String leaf(JsonNode root, String path) {
        JsonNode node = root;
        int start = 0;
        while (start < path.length() && path.charAt(start) != '.' && path.charAt(start) != '[') {
            start++;
        }
        String rest = path.substring(start);
        for (String part : rest.split("(?=[.\\[])")) {
            if (part.isEmpty() || node == null) {
                continue;
            }
            node = part.startsWith("[") ? node.get(Integer.parseInt(part.substring(1, part.length() - 1)))
                    : node.get(part.substring(1));
        }
        if (node == null) {
            return "absent";
        }
        return node.isContainerNode() ? node.size() + " elements" : node.isTextual() ? node.asText() : node.toString();
    }

    /** {@code text} parsed when it is a JSON object, else null. */
    public static JsonNode object(String text) {
        if (!text.startsWith("{")) {
            return null;
        }
        try {
            JsonNode node = MAPPER.readTree(text);
            return node != null && node.isObject() ? node : null;
        } catch (java.io.IOException e) {
            return null;
        }
    }

    /** A leaf for a person: text without quotes, anything else as JSON. */
    public static String text(JsonNode node) {
        return node.isTextual() ? node.asText() : node.toString();
    }
}
