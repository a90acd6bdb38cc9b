package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.Integrator;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import java.io.IOException;

/** A {@link WorldConfig} as trace JSON: gravity, deltaT (exact, with bits), iterations, substeps, integrator. */
final class ConfigJson {
    private ConfigJson() {
    }

    static void write(JsonGenerator g, WorldConfig config) throws IOException {
        g.writeStartObject();
        TraceJson.exact(g, "gravityX", config.gravity().x());
        TraceJson.exact(g, "gravityY", config.gravity().y());
        TraceJson.exact(g, "deltaT", config.deltaT());
        g.writeNumberField("iterations", config.iterations());
        g.writeNumberField("substeps", config.substeps());
        g.writeStringField("integrator", config.integrator().name());
        g.writeEndObject();
    }

    static String text(WorldConfig config) {
        return new String(new TraceJson.Buffer().write(g -> write(g, config)), java.nio.charset.StandardCharsets.UTF_8);
    }

    static WorldConfig read(JsonNode node, String where) {
        String integratorName = TraceJson.text(node, "integrator", where);
        Integrator integrator;
        try {
            integrator = Integrator.valueOf(integratorName);
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ".integrator names no integrator: '" + integratorName + "'");
        }
        try {
            return new WorldConfig(new Vec2(TraceJson.exact(node, "gravityX", where), TraceJson.exact(node, "gravityY", where)),
                    TraceJson.exact(node, "deltaT", where), (int) TraceJson.integer(node, "iterations", where),
                    (int) TraceJson.integer(node, "substeps", where), integrator);
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ": " + e.getMessage(), e);
        }
    }
}
