package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.SleepSettings;
import crappy.world.World;
import java.io.IOException;
import org.junit.jupiter.api.Test;

/**
 * The shipped scene {@code fixtures/scenes/sleeping-stack.json}: a stack of three boxes and a
 * single box, each placed at rest on the ground, fall asleep; a ball dropped from 20 m lands on the
 * single box after about 2 s, which wakes that box alone, and both sleep again once still.
 */
class SleepingSceneTest {
    private static final String[] STACK = {"bottom", "middle", "top"};

    private static SceneBuilder.BuiltScene build() throws IOException {
        return SceneBuilder.build(SceneFiles.readScene(PlainSceneTest.fixture("sleeping-stack.json")));
    }

    private static void run(World world, int updates) {
        for (int i = 0; i < updates; i++) {
            world.update();
        }
    }

    @Test
    void theFilesSleepSettingsReachTheWorld() throws IOException {
        assertEquals(new SleepSettings(true, 0.01, 0.035, 0.5), build().world().config().sleep());
    }

    @Test
    void theRestingBoxesFallAsleepAndTheBallWakesOnlyTheBoxItLandsOn() throws IOException {
        SceneBuilder.BuiltScene built = build();
        World world = built.world();
        Body single = built.named().get("single");
        Body ball = built.named().get("ball");
        // 0.5 s still at 0.02 s per update is 25 updates; the ball falls 20 m in about 2 s (100 updates)
        run(world, 50);
        for (String name : STACK) {
            assertTrue(built.named().get(name).isAsleep(), name + " asleep after 1 s");
        }
        assertTrue(single.isAsleep(), "single asleep after 1 s");
        assertFalse(ball.isAsleep(), "the falling ball is awake");
        long[] stackBits = stackBits(built);
        boolean singleWoke = false;
        for (int i = 50; i < 200; i++) {
            world.update();
            singleWoke |= !single.isAsleep();
        }
        assertTrue(singleWoke, "the ball's landing wakes the box under it");
        assertTrue(single.isAsleep() && ball.isAsleep(), "both asleep again after 4 s");
        for (int i = 0; i < STACK.length; i++) {
            assertTrue(built.named().get(STACK[i]).isAsleep(), STACK[i]);
        }
        assertEquals(java.util.Arrays.toString(stackBits), java.util.Arrays.toString(stackBits(built)),
                "the stack, 4 m away, never woke: not a bit of it moved");
        // resting on the box's top face (y = 1) with its 0.3 radius, give or take the contact slop
        assertEquals(1.3, ball.position().y(), 0.01);
        // it lands square on the box's centre; from then on it is still (|v| <= 0.01 m/s) until it
        // sleeps 0.5 s later, so it cannot creep sideways by more than 0.01 × 0.5 = 5 mm
        assertEquals(4.0, ball.position().x(), 0.005);
    }

    private static long[] stackBits(SceneBuilder.BuiltScene built) {
        long[] bits = new long[3 * STACK.length];
        for (int i = 0; i < STACK.length; i++) {
            Body b = built.named().get(STACK[i]);
            bits[3 * i] = Double.doubleToRawLongBits(b.positionX());
            bits[3 * i + 1] = Double.doubleToRawLongBits(b.positionY());
            bits[3 * i + 2] = Double.doubleToRawLongBits(b.angle());
        }
        return bits;
    }
}
