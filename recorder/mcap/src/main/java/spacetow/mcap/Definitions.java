package spacetow.mcap;

import java.util.Map;
import java.util.TreeMap;

/**
 * The schemas and channels a reader has met, by id. The specification lets a file repeat a Schema
 * or Channel record (in each chunk, again in the summary) but only identically: a second
 * definition of an id with another topic, encoding, schema or content would make the same
 * messages mean two things, so every reader refuses it here rather than keep whichever came first.
 */
final class Definitions {
    private final Map<Integer, Schema> schemas = new TreeMap<>();
    private final Map<Integer, Channel> channels = new TreeMap<>();

    /** Learns {@code record} if it is a Schema or Channel; refuses one that redefines an id differently. */
    void learn(McapRecord record, long offset) throws McapFormatException {
        if (record instanceof Schema s) {
            Schema previous = schemas.putIfAbsent(s.id(), s);
            if (previous != null && !previous.equals(s)) {
                throw conflict(offset, "Schema", "schema " + s.id(), describe(previous), describe(s));
            }
        } else if (record instanceof Channel c) {
            Channel previous = channels.putIfAbsent(c.id(), c);
            if (previous != null && !previous.equals(c)) {
                throw conflict(offset, "Channel", "channel " + c.id(), describe(previous), describe(c));
            }
        }
    }

    Map<Integer, Schema> schemas() {
        return schemas;
    }

    Map<Integer, Channel> channels() {
        return channels;
    }

    private static McapFormatException conflict(long offset, String type, String what, String before, String now) {
        return new McapFormatException(what + " redefined differently", offset, type,
                "the earlier definition (" + before + ")", now);
    }

    private static String describe(Schema s) {
        return "name " + Echo.quote(s.name()) + ", encoding " + Echo.quote(s.encoding()) + ", " + s.data().length
                + " bytes of data";
    }

    private static String describe(Channel c) {
        return "topic " + Echo.quote(c.topic()) + ", schema " + c.schemaId() + ", encoding "
                + Echo.quote(c.messageEncoding());
    }
}
