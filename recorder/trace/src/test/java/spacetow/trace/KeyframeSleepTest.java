package spacetow.trace;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import com.fasterxml.jackson.databind.JsonNode;
import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyState;
import crappy.dynamics.SleepSettings;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * A keyframe's bodies carry {@code asleep} and {@code stillTimeBits} exactly when a body is not in
 * its initial sleep state (awake, still time +0.0), and read back bit for bit; restoring the
 * keyframe into a fresh world gives the same state hash and the same next updates.
 */
class KeyframeSleepTest {
    /** deltaT 1/64 s, a power of two, so still times are exact multiples of it. */
    private static final WorldConfig CONFIG = WorldConfig.DEFAULT.withDeltaT(1.0 / 64.0).withSleep(SleepSettings.ON);

    /** Ground, two boxes resting on it 4 m apart, a ball in free fall far away; in that order. */
    private record Scene(World world, List<Body> bodies) {
        Body body(int index) {
            return bodies.get(index);
        }
    }

    private static Scene scene() {
        World w = new World(CONFIG);
        List<Body> bodies = List.of(
                w.addBody(BodyDef.staticBody(PolygonShape.box(20.0, 0.5)).withPosition(0.0, -0.5)),
                w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(-2.0, 0.5)),
                w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(2.0, 0.5)),
                w.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(50.0, 1000.0)));
        return new Scene(w, bodies);
    }

    /** Both boxes asleep, then the second woken and left awake for 5 updates: 5/64 s still. */
    private static Scene mixedState() {
        Scene s = scene();
        for (int i = 0; i < 2000 && !(s.body(1).isAsleep() && s.body(2).isAsleep()); i++) {
            s.world().update();
        }
        assertTrue(s.body(1).isAsleep() && s.body(2).isAsleep(), "the resting boxes fall asleep");
        s.body(2).wake();
        for (int i = 0; i < 5; i++) {
            s.world().update();
        }
        return s;
    }

    private static JsonNode keyframe(World w) {
        byte[] bytes = new TraceJson.Buffer().write(g -> KeyframeCodec.write(g, w.capture()));
        return TraceJson.parse(bytes, "keyframe");
    }

    @Test
    void onlyBodiesOutOfTheInitialSleepStateCarryTheFields() {
        Scene s = mixedState();
        assertTrue(s.body(1).isAsleep() && !s.body(2).isAsleep() && !s.body(3).isAsleep());
        JsonNode bodies = keyframe(s.world()).path("bodies");
        assertFalse(bodies.get(0).has("asleep") || bodies.get(0).has("stillTimeBits"), "the ground");
        assertTrue(bodies.get(1).path("asleep").asBoolean(), bodies.get(1).toString());
        assertFalse(bodies.get(2).path("asleep").asBoolean(true), bodies.get(2).toString());
        assertEquals(DoubleBits.hex(5.0 / 64.0), bodies.get(2).path("stillTimeBits").asText(), "woken 5 updates ago");
        assertFalse(bodies.get(3).has("asleep") || bodies.get(3).has("stillTimeBits"), "the falling ball");
    }

    @Test
    void aRestoredKeyframeHasTheSameSleepStateAndContinuesBitForBit() {
        Scene first = mixedState();
        World original = first.world();
        JsonNode frame = keyframe(original);
        World restored = scene().world();
        restored.update();
        restored.restore(KeyframeCodec.read(frame, restored::body, id -> null, "keyframe"));
        List<BodyState> a = original.capture().dynamics().bodies();
        List<BodyState> b = restored.capture().dynamics().bodies();
        for (int i = 0; i < a.size(); i++) {
            assertEquals(a.get(i).asleep(), b.get(i).asleep(), "body " + i + " asleep");
            assertEquals(Double.doubleToRawLongBits(a.get(i).stillTime()), Double.doubleToRawLongBits(b.get(i).stillTime()),
                    "body " + i + " still time");
        }
        assertEquals(original.snapshot().stateHash(), restored.snapshot().stateHash());
        for (int k = 1; k <= 100; k++) {
            assertEquals(original.update(), restored.update(), "update " + k + " after the keyframe");
        }
        assertTrue(first.body(2).isAsleep(), "the woken box sleeps again within the 100 updates");
    }
}
