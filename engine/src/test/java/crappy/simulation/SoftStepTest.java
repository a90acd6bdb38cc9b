package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.ImpulseTiming;
import crappy.dynamics.Integrator;
import crappy.dynamics.RevoluteJointDef;
import crappy.dynamics.SoftStep;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;

/**
 * The soft step (contacts solved inside the sub-steps, {@link SoftStep}) at one iteration per
 * update of 1/60 s, the way Box2D v3 runs: closed-form checks of resting, free flight, stacking,
 * bouncing, connectors and joints.
 */
class SoftStepTest {
    private static final double G = 9.81;
    private static final double DELTA_T = 1.0 / 60;

    /** One iteration of {@code substeps} soft sub-steps per 1/60 s update, one biased pass, relax on. */
    static WorldConfig soft(int substeps) {
        return new WorldConfig(new Vec2(0, -G), DELTA_T, 1, substeps, Integrator.SEMI_IMPLICIT_EULER,
                new ContactSettings(1, 3, ImpulseTiming.NEXT_ITERATION, SoftStep.ON));
    }

    /**
     * A unit box set down touching a floor sinks to where the contact spring holds its weight and
     * stays. At 4 sub-steps the spring is 30 Hz, doubled against a static body: ω = 2π·60. Each of
     * its two points carries half the weight through a normal mass m_n = m/2.5 (1/m + r²/I with
     * r = 0.5, I = m/6), and a biased pass leaves a point still where σβ·m_n·s balances ι·(m/2)·g·h,
     * s = −(m / 2m_n)·g/ω² = −1.25·g/ω² (7e-5 m+). Tolerances: the depth within 1e-9 m after 10 s
     * (the over-damped spring's slow mode decays as exp(−ω t/2ζ): e⁻¹⁸⁸ by then), no update after
     * the first second further than 1e-9 m from it, and no sideways drift above 1e-7 m (the two
     * points solved one after the other differ by rounding only).
     */
    @Test
    void restingBoxSinksToItsSpringDeflectionAndStays() {
        World world = new World(soft(4));
        ContactScenes.floor(world, 5, 0.6, 0.0);
        Body box = ContactScenes.dynamic(world, PolygonShape.box(0.5, 0.5), 0, 0.5, 0.6, 0.0);
        double omega = 2 * 2 * DMath.PI * 30;
        double depth = 1.25 * G / (omega * omega);
        double[] y = new double[600];
        for (int u = 0; u < y.length; u++) {
            world.update();
            y[u] = box.positionY();
        }
        double rest = y[y.length - 1];
        System.out.printf("soft resting box: depth %.6e (closed form %.6e), x %.3e%n", 0.5 - rest, depth,
                box.positionX());
        assertEquals(depth, 0.5 - rest, 1e-9, "resting depth");
        for (int u = 60; u < y.length; u++) {
            assertEquals(rest, y[u], 1e-9, "update " + (u + 1));
        }
        assertEquals(0.0, box.positionX(), 1e-7, "sideways drift");
        assertEquals(0.0, box.angle(), 1e-7, "tilt");
    }

    /**
     * A box (a two-point contact) and a ball (a one-point contact) resting on one floor, in one
     * world: the soft step packs their constraints one after the other with no gap, and since they
     * share only the floor, which the solver never moves, each ends where it ends alone, to the
     * bit. The ball's one point carries its whole weight through a normal mass m_n = m (its arm
     * is along the normal), so it sinks to g/ω², where ω = 2π·60 as for the box; tolerance 1e-9 m
     * as for the box.
     */
    @Test
    void boxAndBallOnOneFloorEachRestAsAlone() {
        World both = new World(soft(4));
        ContactScenes.floor(both, 5, 0.6, 0.0);
        Body box = ContactScenes.dynamic(both, PolygonShape.box(0.5, 0.5), -2, 0.5, 0.6, 0.0);
        Body ball = ContactScenes.dynamic(both, CircleShape.of(0.5), 2, 0.5, 0.6, 0.0);
        World boxWorld = new World(soft(4));
        ContactScenes.floor(boxWorld, 5, 0.6, 0.0);
        Body boxAlone = ContactScenes.dynamic(boxWorld, PolygonShape.box(0.5, 0.5), -2, 0.5, 0.6, 0.0);
        World ballWorld = new World(soft(4));
        ContactScenes.floor(ballWorld, 5, 0.6, 0.0);
        Body ballAlone = ContactScenes.dynamic(ballWorld, CircleShape.of(0.5), 2, 0.5, 0.6, 0.0);
        for (int u = 0; u < 600; u++) {
            both.update();
            boxWorld.update();
            ballWorld.update();
            assertEquals(Double.doubleToLongBits(boxAlone.positionY()), Double.doubleToLongBits(box.positionY()),
                    "box y, update " + (u + 1));
            assertEquals(Double.doubleToLongBits(ballAlone.positionY()), Double.doubleToLongBits(ball.positionY()),
                    "ball y, update " + (u + 1));
        }
        double omega = 2 * 2 * DMath.PI * 30;
        System.out.printf("soft resting ball: depth %.6e (closed form %.6e)%n", 0.5 - ball.positionY(),
                G / (omega * omega));
        assertEquals(G / (omega * omega), 0.5 - ball.positionY(), 1e-9, "ball's resting depth");
        assertEquals(1.25 * G / (omega * omega), 0.5 - box.positionY(), 1e-9, "box's resting depth");
    }

    /**
     * Without contacts a soft step is semi-implicit Euler's sub-steps: a thrown, spinning ball
     * follows y_n = y₀ + v₀·n·h − g·h²·n(n+1)/2 (within 1e-12 m over 2 s), and bit for bit the
     * path of the iteration mode with the same sub-steps.
     */
    @Test
    void freeFlightIsSemiImplicitEulerToTheBit() {
        WorldConfig soft = soft(4);
        WorldConfig plain = soft.withContacts(new ContactSettings(1, 3, ImpulseTiming.NEXT_ITERATION));
        World softWorld = new World(soft);
        Body a = thrownBall(softWorld);
        World plainWorld = new World(plain);
        Body b = thrownBall(plainWorld);
        double h = soft.substepDeltaT();
        for (int u = 1; u <= 120; u++) {
            softWorld.update();
            plainWorld.update();
            long n = 4L * u;
            double expected = 10.0 + 3.0 * n * h - G * h * h * n * (n + 1) / 2;
            assertEquals(expected, a.positionY(), 1e-12, "update " + u);
            assertEquals(Double.doubleToRawLongBits(b.positionY()), Double.doubleToRawLongBits(a.positionY()));
            assertEquals(Double.doubleToRawLongBits(b.positionX()), Double.doubleToRawLongBits(a.positionX()));
            assertEquals(Double.doubleToRawLongBits(b.angle()), Double.doubleToRawLongBits(a.angle()));
            assertEquals(Double.doubleToRawLongBits(b.angleCos()), Double.doubleToRawLongBits(a.angleCos()));
        }
    }

    private static Body thrownBall(World world) {
        return world.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0, 10).withVelocity(1.5, 3.0)
                .withAngularVelocity(7.0));
    }

    /**
     * Ten unit boxes stand for 60 s at 4 and 8 sub-steps: the top box stays within 5 cm of where
     * it was after half a second (the bound {@link StackTest} holds the coarse settings to, a tenth
     * of the offset at which a box would pass its support's edge). At 2 sub-steps the spring (15
     * Hz: an eighth of the sub-step rate) is too soft for ten boxes: printed, not asserted.
     */
    @ParameterizedTest(name = "{0} sub-steps")
    @ValueSource(ints = {4, 8})
    void tenBoxStackStands(int substeps) {
        double drift = StackTest.topDrift(soft(substeps));
        System.out.printf("soft stack, %d sub-steps: top drift %.4f (2 sub-steps: %.4f)%n", substeps, drift,
                substeps == 4 ? StackTest.topDrift(soft(2)) : Double.NaN);
        assertTrue(drift < 0.05, "top box drifted " + drift);
    }

    /**
     * A ball dropped 1 m rises to e²·h less semi-implicit Euler's flight loss, within the band
     * {@link BounceTest#band} gives the iteration mode, widened below by e²·u·h: the bounce takes
     * the fastest approach the biased passes met, which is the approach of the sub-step that
     * reached the floor, up to one sub-step's gravity g·h slower than the speed u at the floor,
     * and a launch speed e·(u − g·h) rises e²·u·h less.
     */
    @ParameterizedTest(name = "e = {0}")
    @ValueSource(doubles = {0.5, 0.8})
    void bounceRisesToESquaredH(double e) {
        for (int substeps : new int[] {4, 8}) {
            WorldConfig config = soft(substeps);
            double apex = BounceTest.firstApex(config, e, 1.0);
            double[] band = BounceTest.band(config, e);
            double u = Math.sqrt(2 * G);
            double low = band[0] - e * e * u * config.substepDeltaT();
            System.out.printf("soft bounce e=%.1f, %d sub-steps: apex − e²h = %.4f, band [%.4f, %.4f]%n", e, substeps,
                    apex - e * e, low, band[1]);
            assertTrue(apex - e * e >= low && apex - e * e <= band[1], substeps + " sub-steps: apex " + apex);
        }
    }

    /**
     * Connectors act in every sub-step: a mass on a spring of period 1 s keeps its period within
     * 0.5 % (semi-implicit Euler's own error at ω·h = 2π/240 is (ωh)²/24 ≈ 3e-5) and its energy
     * within ω·h of ½kA² (its bounded wobble is about ω·h/2).
     */
    @Test
    void springKeepsItsPeriod() {
        WorldConfig config = soft(4);
        SpringMassTest.Run run = SpringMassTest.hang(config, 20);
        double omegaH = 2 * DMath.PI * config.substepDeltaT();
        System.out.printf("soft spring-mass: period %.6f, energy drift %.3e%n", run.measuredPeriod(),
                run.maxEnergyDrift());
        assertEquals(1.0, run.measuredPeriod(), 0.005, "period");
        assertTrue(run.maxEnergyDrift() < omegaH, "energy drift " + run.maxEnergyDrift());
    }

    /**
     * Joints keep their solve per iteration after the soft contacts: a 1 m rod swinging from a
     * hinge keeps its pinned end within 1 mm of the pivot over 10 s.
     */
    @Test
    void hingeHoldsTheRodUnderTheSoftStep() {
        World world = new World(soft(4));
        Body pivot = world.addBody(BodyDef.staticBody(CircleShape.of(0.05)));
        Body rod = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.02, new Vec2(0.5, 0.0), 0.0)));
        world.addJoint(RevoluteJointDef.hinge(pivot, rod, Vec2.ZERO));
        double worst = 0;
        for (int u = 0; u < 600; u++) {
            world.update();
            worst = Math.max(worst, rod.position().length());
        }
        System.out.printf("soft hinge: worst pivot error %.3e m%n", worst);
        assertTrue(worst < 1e-3, "pivot error " + worst);
    }
}
