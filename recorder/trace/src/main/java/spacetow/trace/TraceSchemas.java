package spacetow.trace;

import java.io.IOException;
import java.io.InputStream;
import java.io.UncheckedIOException;

/**
 * The JSON Schemas traces embed, read from the class path byte for byte. The keyframe schema's
 * configuration allows the three contact-settings fields, which keyframes of runs at the default
 * contact settings leave out.
 */
final class TraceSchemas {
    private TraceSchemas() {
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
}
