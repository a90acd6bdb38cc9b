package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * A stack of ten unit boxes (1 mm apart at the start) on a floor stands for 60 simulated seconds:
 * the top box stays near where it was after the first half second.
 *
 * <p>At the default configuration within 1 cm (1% of its size). At one iteration per update with
 * {@link ImpulseTiming#THIS_ITERATION} ({@link CoarseSettings}: RK4 and semi-implicit Euler, deltaT
 * 1/60 and 0.02), standing takes 32 velocity and 6 position passes per iteration: the top box then
 * stays within 5 cm (5% of its size). 5 cm is a tenth of the 0.5 m offset at which a box's centre
 * would pass its support's edge; a stack that has begun to topple or slide apart passes it within
 * seconds. With the fast presets' 8/3 passes the stack does not stand at one iteration per update
 * (printed, not asserted: the top box sways by tens of centimetres or the stack falls), since ten
 * boxes need more sequential passes than that to carry the load from the top to the floor in one
 * solve.
 *
 * <p>Passes: more position passes remove more of each iteration's sinking with NEXT_ITERATION,
 * more velocity passes converge the load path further with THIS_ITERATION; both show as less
 * compression of the stack (10 m minus the height of the top box's top) after 5 s at 2
 * iterations per update, RK4, deltaT 1/60. With THIS_ITERATION the gain stops once the passes
 * have converged (measured 6.1 mm at 16 passes, 6.5 mm at 32): what is left is the penetration
 * that the slop (0.5 mm per contact, ten contacts) and one position pass leave, which more
 * velocity passes cannot remove.
 */
class StackTest {
    static final int BOXES = 10;
    private static final ContactSettings STANDING_PASSES = new ContactSettings(32, 6, ImpulseTiming.THIS_ITERATION);

    /** Builds the stack; boxes start 1 mm apart so nothing overlaps at the start. */
    static Body[] stack(World world) {
        ContactScenes.floor(world, 10, 0.6, 0.0);
        Body[] boxes = new Body[BOXES];
        for (int i = 0; i < BOXES; i++) {
            boxes[i] = ContactScenes.dynamic(world, PolygonShape.box(0.5, 0.5), 0, 0.5 + i * 1.001, 0.6, 0.0);
        }
        return boxes;
    }

    /** Worst distance of the top box from its position after 0.5 s, over 60 s. */
    static double topDrift(WorldConfig config) {
        World world = new World(config);
        Body[] boxes = stack(world);
        run(world, 0.5);
        Body top = boxes[BOXES - 1];
        Vec2 rest = top.position();
        double worst = 0;
        long updates = Math.round(60 / config.deltaT());
        for (long i = 0; i < updates; i++) {
            world.update();
            worst = Math.max(worst, top.position().minus(rest).length());
        }
        return worst;
    }

    static double compression(WorldConfig config) {
        World world = new World(config);
        Body[] boxes = stack(world);
        run(world, 5);
        return BOXES - (boxes[BOXES - 1].position().y() + 0.5);
    }

    private static void run(World world, double seconds) {
        long updates = Math.round(seconds / world.config().deltaT());
        for (long i = 0; i < updates; i++) {
            world.update();
        }
    }

    /** The default configuration, then one iteration per update with same-iteration impulses and 32/6 passes. */
    static Stream<Named<WorldConfig>> settings() {
        return Stream.concat(Stream.of(WorldConfig.DEFAULT), CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1)
                .stream().map(c -> c.withContacts(STANDING_PASSES))).map(CoarseSettings::named);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void tenBoxStackStandsForSixtySeconds(WorldConfig config) {
        double drift = topDrift(config);
        String where = CoarseSettings.label(config);
        if (CoarseSettings.isDefault(config)) {
            System.out.printf("stack %s: top drift %.4f%n", where, drift);
            assertTrue(drift < 0.01, where + ": top box drifted " + drift);
            return;
        }
        double presetDrift = topDrift(config.withContacts(CoarseSettings.contacts(ImpulseTiming.THIS_ITERATION)));
        System.out.printf("stack %s: top drift %.4f with 32/6 passes, %.4f with 8/3%n", where, drift, presetDrift);
        assertTrue(drift < 0.05, where + ", 32/6 passes: top box drifted " + drift);
    }

    @Test
    void morePassesCompressTheStackLess() {
        WorldConfig base = CoarseSettings.config(Integrator.RK4, 1.0 / 60, 2, 1,
                ImpulseTiming.NEXT_ITERATION);
        double previous = Double.POSITIVE_INFINITY;
        for (int positionPasses : new int[] {1, 3, 6}) {
            double c = compression(base.withContacts(new ContactSettings(8, positionPasses, ImpulseTiming.NEXT_ITERATION)));
            System.out.printf("stack NEXT_ITERATION 8/%d passes: compression %.4f%n", positionPasses, c);
            assertTrue(c < previous, "NEXT_ITERATION, 8/" + positionPasses + " passes: compression " + c
                    + " is not below " + previous);
            previous = c;
        }
        previous = Double.POSITIVE_INFINITY;
        for (int velocityPasses : new int[] {4, 8, 16}) {
            double c = compression(base.withContacts(new ContactSettings(velocityPasses, 1, ImpulseTiming.THIS_ITERATION)));
            System.out.printf("stack THIS_ITERATION %d/1 passes: compression %.4f%n", velocityPasses, c);
            assertTrue(c < previous, "THIS_ITERATION, " + velocityPasses + "/1 passes: compression " + c
                    + " is not below " + previous);
            previous = c;
        }
    }
}
