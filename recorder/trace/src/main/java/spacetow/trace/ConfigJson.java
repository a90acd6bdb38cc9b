package spacetow.trace;

import com.fasterxml.jackson.core.JsonGenerator;
import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import java.io.IOException;

/**
 * A {@link WorldConfig} as trace JSON: gravity, deltaT (exact, with bits), iterations, substeps,
 * integrator, and the contact settings ({@code velocityPasses}, {@code positionPasses},
 * {@code impulseTiming}) only when they differ from {@link ContactSettings#DEFAULT}, with the soft
 * step ({@code softStep}, {@code contactHertz}, {@code contactDampingRatio}, {@code pushOutSpeed},
 * the doubles exact with bits, {@code relax}) only when it differs from {@link SoftStep#OFF}, and the sleep
 * settings ({@code sleep}, {@code sleepLinearTolerance}, {@code sleepAngularTolerance},
 * {@code timeToSleep}, the doubles exact with bits) only when they differ from
 * {@link SleepSettings#OFF}. Leaving the defaults out keeps every trace recorded before these
 * settings existed byte for byte what a recording of the same run gives today; a reader takes
 * each absent field as its default.
 */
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
        ContactSettings contacts = config.contacts();
        if (!contacts.isDefault()) {
            g.writeNumberField("velocityPasses", contacts.velocityPasses());
            g.writeNumberField("positionPasses", contacts.positionPasses());
            g.writeStringField("impulseTiming", contacts.timing().name());
            SoftStep soft = contacts.softStep();
            if (!soft.equals(SoftStep.OFF)) {
                g.writeBooleanField("softStep", soft.enabled());
                TraceJson.exact(g, "contactHertz", soft.contactHertz());
                TraceJson.exact(g, "contactDampingRatio", soft.dampingRatio());
                TraceJson.exact(g, "pushOutSpeed", soft.pushOutSpeed());
                g.writeBooleanField("relax", soft.relax());
            }
        }
        SleepSettings sleep = config.sleep();
        if (!sleep.isDefault()) {
            g.writeBooleanField("sleep", sleep.enabled());
            TraceJson.exact(g, "sleepLinearTolerance", sleep.linearTolerance());
            TraceJson.exact(g, "sleepAngularTolerance", sleep.angularTolerance());
            TraceJson.exact(g, "timeToSleep", sleep.timeToSleep());
        }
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
        ContactSettings contacts = contacts(node, where);
        try {
            SleepSettings sleep = sleep(node, where);
            return new WorldConfig(new Vec2(TraceJson.exact(node, "gravityX", where), TraceJson.exact(node, "gravityY", where)),
                    TraceJson.exact(node, "deltaT", where), (int) TraceJson.integer(node, "iterations", where),
                    (int) TraceJson.integer(node, "substeps", where), integrator, contacts, sleep);
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ": " + e.getMessage(), e);
        }
    }

    /** The contact settings of a configuration object; each absent field is its default. */
    private static ContactSettings contacts(JsonNode node, String where) {
        int velocityPasses = passes(node, "velocityPasses", ContactSettings.DEFAULT_VELOCITY_PASSES, 1, where);
        int positionPasses = passes(node, "positionPasses", ContactSettings.DEFAULT_POSITION_PASSES, 0, where);
        ImpulseTiming timing = ContactSettings.DEFAULT.timing();
        if (node.has("impulseTiming")) {
            String name = TraceJson.text(node, "impulseTiming", where);
            timing = timing(name);
            if (timing == null) {
                throw new TraceFormatException(where + ".impulseTiming must be one of " + timingNames() + " but was '"
                        + name + "'");
            }
        }
        return new ContactSettings(velocityPasses, positionPasses, timing, softStep(node, where));
    }

    /** The soft step of a configuration object; each absent field is its {@link SoftStep#OFF} value. */
    private static SoftStep softStep(JsonNode node, String where) {
        try {
            return new SoftStep(flag(node, "softStep", SoftStep.OFF.enabled(), where),
                    optionalExact(node, "contactHertz", SoftStep.DEFAULT_CONTACT_HERTZ, where),
                    optionalExact(node, "contactDampingRatio", SoftStep.DEFAULT_DAMPING_RATIO, where),
                    optionalExact(node, "pushOutSpeed", SoftStep.DEFAULT_PUSH_OUT_SPEED, where),
                    flag(node, "relax", SoftStep.OFF.relax(), where));
        } catch (IllegalArgumentException e) {
            throw new TraceFormatException(where + ": " + e.getMessage(), e);
        }
    }

    private static boolean flag(JsonNode node, String name, boolean fallback, String where) {
        if (!node.has(name)) {
            return fallback;
        }
        JsonNode raw = node.get(name);
        if (!raw.isBoolean()) {
            throw new TraceFormatException(where + "." + name + " must be true or false but was " + raw);
        }
        return raw.booleanValue();
    }

    /** The sleep settings of a configuration object; each absent field is its default. */
    private static SleepSettings sleep(JsonNode node, String where) {
        boolean enabled = flag(node, "sleep", SleepSettings.OFF.enabled(), where);
        return new SleepSettings(enabled, optionalExact(node, "sleepLinearTolerance", SleepSettings.DEFAULT_LINEAR_TOLERANCE, where),
                optionalExact(node, "sleepAngularTolerance", SleepSettings.DEFAULT_ANGULAR_TOLERANCE, where),
                optionalExact(node, "timeToSleep", SleepSettings.DEFAULT_TIME_TO_SLEEP, where));
    }

    private static double optionalExact(JsonNode node, String name, double fallback, String where) {
        return node.has(name + "Bits") ? TraceJson.exact(node, name, where) : fallback;
    }

    private static int passes(JsonNode node, String name, int fallback, int min, String where) {
        if (!node.has(name)) {
            return fallback;
        }
        JsonNode raw = node.get(name);
        if (!raw.isIntegralNumber()) {
            // TraceJson.integer would truncate 2.5 to 2; a pass count must be written as an integer
            throw new TraceFormatException(where + "." + name + " must be an integer but was " + raw);
        }
        long value = TraceJson.integer(node, name, where);
        if (value < min || value > Integer.MAX_VALUE) {
            throw new TraceFormatException(where + "." + name + " must be an integer from " + min + " to "
                    + Integer.MAX_VALUE + " but was " + value);
        }
        return (int) value;
    }

    private static ImpulseTiming timing(String name) {
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            if (timing.name().equals(name)) {
                return timing;
            }
        }
        return null;
    }

    private static String timingNames() {
        StringBuilder sb = new StringBuilder();
        for (ImpulseTiming timing : ImpulseTiming.values()) {
            sb.append(sb.length() == 0 ? "" : ", ").append(timing.name());
        }
        return sb.toString();
    }
}
