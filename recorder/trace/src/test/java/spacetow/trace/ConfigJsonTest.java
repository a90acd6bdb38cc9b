package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import java.nio.charset.StandardCharsets;
import java.util.Map;
import org.junit.jupiter.api.Test;

/**
 * The world configuration as trace JSON: contact and sleep settings written only when not the
 * defaults, read back in full.
 */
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
    void theSoftStepIsWrittenAfterTheTimingWithItsBitsAndReadBackExactly() {
        WorldConfig config = CUSTOM.withContacts(new ContactSettings(1, 3, ImpulseTiming.NEXT_ITERATION,
                new SoftStep(true, 1.0 / 3.0, 0.1 + 0.2, 3.0, false)));
        String text = ConfigJson.text(config);
        assertTrue(text.contains("\"impulseTiming\":\"NEXT_ITERATION\",\"softStep\":true,\"contactHertz\":"), text);
        assertTrue(text.endsWith("\"relax\":false}"), text);
        assertEquals(config, ConfigJson.read(json(text), WHERE));
        assertFalse(ConfigJson.text(CUSTOM).contains("softStep"), "the soft step off is not written");
        String badHertz = ConfigJson.text(CUSTOM).replace("}", ",\"softStep\":true,\"contactHertz\":-1.0,"
                + "\"contactHertzBits\":\"bff0000000000000\"}");
        assertEquals(WHERE + ": soft step contactHertz must be > 0 and finite but was -1.0",
                assertThrows(TraceFormatException.class, () -> ConfigJson.read(json(badHertz), WHERE)).getMessage());
        String badFlag = ConfigJson.text(CUSTOM).replace("}", ",\"softStep\":1}");
        assertEquals(WHERE + ".softStep must be true or false but was 1",
                assertThrows(TraceFormatException.class, () -> ConfigJson.read(json(badFlag), WHERE)).getMessage());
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
        assertRejected(cases);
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

    /** Tolerances whose decimal text would not give their bits back if rounded: 0.1 + 0.2, π/90, 1/3. */
    private static final SleepSettings ODD_SLEEP = new SleepSettings(true, 0.1 + 0.2, Math.PI / 90.0, 1.0 / 3.0);

    @Test
    void sleepSettingsAreWrittenLastWithTheirBitsAndReadBackExactly() {
        WorldConfig config = CUSTOM.withSleep(ODD_SLEEP);
        String text = ConfigJson.text(config);
        assertTrue(text.endsWith("\"impulseTiming\":\"THIS_ITERATION\",\"sleep\":true,"
                + "\"sleepLinearTolerance\":0.30000000000000004,\"sleepLinearToleranceBits\":\"3fd3333333333334\","
                + "\"sleepAngularTolerance\":0.03490658503988659,\"sleepAngularToleranceBits\":\"3fa1df46a2529d39\","
                + "\"timeToSleep\":0.3333333333333333,\"timeToSleepBits\":\"3fd5555555555555\"}"), text);
        SleepSettings back = ConfigJson.read(json(text), WHERE).sleep();
        assertTrue(back.enabled());
        assertEquals(Double.doubleToRawLongBits(ODD_SLEEP.linearTolerance()), Double.doubleToRawLongBits(back.linearTolerance()));
        assertEquals(Double.doubleToRawLongBits(ODD_SLEEP.angularTolerance()), Double.doubleToRawLongBits(back.angularTolerance()));
        assertEquals(Double.doubleToRawLongBits(ODD_SLEEP.timeToSleep()), Double.doubleToRawLongBits(back.timeToSleep()));
        assertEquals(config, ConfigJson.read(json(text), WHERE));
    }

    @Test
    void sleepingOffWithOtherTolerancesIsStillWritten() {
        WorldConfig config = WorldConfig.DEFAULT.withSleep(ODD_SLEEP.withEnabled(false));
        String text = ConfigJson.text(config);
        assertTrue(text.contains("\"integrator\":\"SEMI_IMPLICIT_EULER\",\"sleep\":false,"), text);
        assertEquals(config, ConfigJson.read(json(text), WHERE));
    }

    @Test
    void absentSleepFieldsAreTheDefaults() {
        assertEquals(SleepSettings.OFF, ConfigJson.read(json(ConfigJson.text(WorldConfig.DEFAULT)), WHERE).sleep());
        assertFalse(ConfigJson.text(WorldConfig.DEFAULT.withSleep(SleepSettings.OFF)).contains("sleep"));
        String onlySwitch = ConfigJson.text(WorldConfig.DEFAULT).replace("}", ",\"sleep\":true}");
        assertEquals(SleepSettings.ON, ConfigJson.read(json(onlySwitch), WHERE).sleep());
        String onlyTime = ConfigJson.text(WorldConfig.DEFAULT).replace("}", ",\"timeToSleep\":2.0,"
                + "\"timeToSleepBits\":\"4000000000000000\"}");
        assertEquals(new SleepSettings(false, SleepSettings.DEFAULT_LINEAR_TOLERANCE,
                SleepSettings.DEFAULT_ANGULAR_TOLERANCE, 2.0), ConfigJson.read(json(onlyTime), WHERE).sleep());
    }

    @Test
    void badSleepValuesNameTheFieldTheValueAndWhatWasExpected() {
        Map<String, String> cases = Map.of(
                "\"sleep\":\"yes\"", WHERE + ".sleep must be true or false but was \"yes\"",
                "\"sleep\":1", WHERE + ".sleep must be true or false but was 1",
                "\"sleepLinearToleranceBits\":\"bff0000000000000\"", WHERE
                        + ": sleep linearTolerance must be >= 0 and finite but was -1.0",
                "\"sleepAngularToleranceBits\":\"7ff8000000000000\"", WHERE
                        + ": sleep angularTolerance must be >= 0 and finite but was NaN",
                "\"timeToSleepBits\":\"0000000000000000\"", WHERE + ": sleep timeToSleep must be > 0 and finite but was 0.0");
        assertRejected(cases);
    }

    @Test
    void theKeyframeSchemaAllowsTheSleepFieldsAsOptional() {
        JsonNode config = TraceJson.parse(TraceSchemas.bytes(TraceChannel.KEYFRAMES), "schema").path("$defs").path("config");
        JsonNode properties = config.path("properties");
        assertEquals("boolean", properties.path("sleep").path("type").asText());
        for (String name : new String[] {"sleepLinearTolerance", "sleepAngularTolerance", "timeToSleep"}) {
            assertTrue(properties.has(name) && properties.has(name + "Bits"), name);
        }
        assertFalse(config.path("required").toString().contains("leep"), "the sleep fields stay optional");
    }

    /** Each key: a field appended to the default configuration's JSON; each value: the exact message reading it gives. */
    private static void assertRejected(Map<String, String> cases) {
        for (Map.Entry<String, String> c : cases.entrySet()) {
            String text = ConfigJson.text(WorldConfig.DEFAULT).replace("}", "," + c.getKey() + "}");
            TraceFormatException e = assertThrows(TraceFormatException.class, () -> ConfigJson.read(json(text), WHERE),
                    c.getKey());
            assertEquals(c.getValue(), e.getMessage(), c.getKey());
        }
    }
}
