package spacetow.trace;

import com.fasterxml.jackson.core.JsonProcessingException;
import com.fasterxml.jackson.databind.node.ArrayNode;
import com.fasterxml.jackson.databind.node.ObjectNode;
import crappy.dynamics.ImpulseTiming;
import crappy.world.WorldConfig;
import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

/**
 * The JSON Schemas traces embed, read from the class path byte for byte. The shipped keyframe
 * schema describes a configuration with the default contact settings, whose fields keyframes
 * leave out; a run with other contact settings writes them, so its trace embeds that schema with
 * the three optional fields added to {@code $defs.config}. Traces of default runs therefore embed
 * exactly the bytes they always have.
 */
final class TraceSchemas {
    private TraceSchemas() {
    }

    /** The schema {@code channel} has in a trace of a run with configuration {@code config}. */
    static byte[] bytes(TraceChannel channel, WorldConfig config) {
        byte[] shipped = bytes(channel);
        if (channel != TraceChannel.KEYFRAMES || config.contacts().isDefault()) {
            return shipped;
        }
        return withContactFields(shipped);
    }

    static byte[] bytes(TraceChannel channel) {
        String resource = channel.schemaResource();
        try (InputStream in = TraceSchemas.class.getResourceAsStream(resource)) {
            if (in == null) {
                throw new IllegalStateException("schema resource " + resource + " is missing from the class path");
            }
            return in.readAllBytes();
        } catch (IOException e) {
            throw new UncheckedIOException("cannot read schema resource " + resource, e);
        }
    }

    /** The keyframe schema with velocityPasses, positionPasses and impulseTiming allowed in {@code $defs.config}. */
    static byte[] withContactFields(byte[] keyframeSchema) {
        ObjectNode schema = (ObjectNode) TraceJson.parse(keyframeSchema, "the keyframe schema");
        ObjectNode properties = (ObjectNode) schema.path("$defs").path("config").path("properties");
        properties.putObject("velocityPasses").put("type", "integer").put("minimum", 1);
        properties.putObject("positionPasses").put("type", "integer").put("minimum", 0);
        ArrayNode timings = properties.putObject("impulseTiming").putArray("enum");
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            timings.add(timing.name());
        }
        try {
            // compact: the pretty printer's line ends follow the platform, these bytes must not
            return TraceJson.MAPPER.writeValueAsBytes(schema);
        } catch (JsonProcessingException e) {
            throw new UncheckedIOException("cannot write the keyframe schema", e);
        }
    }
}
