package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import org.junit.jupiter.api.Test;

/** The world configuration as trace JSON: contact settings written only when not the defaults, read back in full. */
class ConfigJsonTest {
    private static final String WHERE = "metadata world_config";
    private static final WorldConfig CUSTOM = new WorldConfig(new Vec2(0.0, -0.95), 0.02, 5, 1, Integrator.RK4,
            new ContactSettings(8, 3, ImpulseTiming.THIS_ITERATION));

    private static JsonNode json(String text) {
        return TraceJson.parse(text.getBytes(StandardCharsets.UTF_8), WHERE);
    }

    @Test
    void defaultContactSettingsAreNotWrittenSoTheTextIsAsBefore() {
        // The text every trace recorded before contact settings existed holds for the engine defaults.
        assertEquals("{\"gravityX\":0.0,\"gravityXBits\":\"0000000000000000\",\"gravityY\":-9.81,"
                + "\"gravityYBits\":\"c0239eb851eb851f\",\"deltaT\":0.02,\"deltaTBits\":\"3f947ae147ae147b\","
                + "\"iterations\":100,\"substeps\":2,\"integrator\":\"SEMI_IMPLICIT_EULER\"}",
                ConfigJson.text(WorldConfig.DEFAULT));
    }

    @Test
    void otherContactSettingsAreWrittenAfterTheIntegratorAndReadBack() {
        String text = ConfigJson.text(CUSTOM);
        assertTrue(text.endsWith("\"integrator\":\"RK4\",\"velocityPasses\":8,\"positionPasses\":3,"
                + "\"impulseTiming\":\"THIS_ITERATION\"}"), text);
        assertEquals(CUSTOM, ConfigJson.read(json(text), WHERE));
    }

    @Test
    void oneNonDefaultFieldWritesAllThree() {
        WorldConfig config = WorldConfig.DEFAULT.withContacts(new ContactSettings(4, 2, ImpulseTiming.THIS_ITERATION));
        String text = ConfigJson.text(config);
        assertTrue(text.contains("\"velocityPasses\":4,\"positionPasses\":2,\"impulseTiming\":\"THIS_ITERATION\""), text);
        assertEquals(config, ConfigJson.read(json(text), WHERE));
    }

    @Test
    void absentContactFieldsAreTheDefaults() {
        assertEquals(ContactSettings.DEFAULT,
                ConfigJson.read(json(ConfigJson.text(WorldConfig.DEFAULT)), WHERE).contacts());
        String onlyTiming = ConfigJson.text(WorldConfig.DEFAULT).replace("}", ",\"impulseTiming\":\"THIS_ITERATION\"}");
        assertEquals(new ContactSettings(4, 2, ImpulseTiming.THIS_ITERATION),
                ConfigJson.read(json(onlyTiming), WHERE).contacts());
        String onlyPositions = ConfigJson.text(WorldConfig.DEFAULT).replace("}", ",\"positionPasses\":0}");
        assertEquals(new ContactSettings(4, 0, ImpulseTiming.NEXT_ITERATION),
                ConfigJson.read(json(onlyPositions), WHERE).contacts());
    }

    @Test
    void badContactValuesNameTheFieldTheValueAndWhatWasExpected() {
        Map<String, String> cases = Map.of(
                "\"velocityPasses\":0", WHERE + ".velocityPasses must be an integer from 1 to 2147483647 but was 0",
                "\"positionPasses\":-1", WHERE + ".positionPasses must be an integer from 0 to 2147483647 but was -1",
                "\"velocityPasses\":4294967297", WHERE + ".velocityPasses must be an integer from 1 to 2147483647 but was"
                        + " 4294967297",
                "\"velocityPasses\":2.5", WHERE + ".velocityPasses must be an integer but was 2.5",
                "\"positionPasses\":\"2\"", WHERE + ".positionPasses must be an integer but was \"2\"",
                "\"impulseTiming\":\"thisIteration\"", WHERE + ".impulseTiming must be one of NEXT_ITERATION,"
                        + " THIS_ITERATION but was 'thisIteration'",
                "\"impulseTiming\":3", WHERE + ".impulseTiming must be a string but was 3");
        for (Map.Entry<String, String> c : cases.entrySet()) {
            String text = ConfigJson.text(WorldConfig.DEFAULT).replace("}", "," + c.getKey() + "}");
            TraceFormatException e = assertThrows(TraceFormatException.class, () -> ConfigJson.read(json(text), WHERE),
                    c.getKey());
            assertEquals(c.getValue(), e.getMessage(), c.getKey());
        }
    }

    @Test
    void theKeyframeSchemaAllowsTheContactFieldsAsOptional() {
        JsonNode config = TraceJson.parse(TraceSchemas.bytes(TraceChannel.KEYFRAMES), "schema").path("$defs").path("config");
        JsonNode properties = config.path("properties");
        assertEquals(1, properties.path("velocityPasses").path("minimum").asInt());
        assertEquals(0, properties.path("positionPasses").path("minimum").asInt());
        assertEquals("[\"NEXT_ITERATION\",\"THIS_ITERATION\"]", properties.path("impulseTiming").path("enum").toString());
        assertFalse(config.path("required").toString().contains("Passes"), "the contact fields stay optional");
    }
}
