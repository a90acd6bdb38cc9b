package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.Integrator;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.EnumSource;

/**
 * Free fall and projectile motion under constant gravity against x = x0 + v0·t, y = y0 + v0·t - g·t²/2.
 *
 * <p>Semi-implicit Euler's discrete solution is known in closed form: v_n = v0 - g·n·h exactly and
 * y_n = y0 + v0·t - g·t²/2 - g·t·h/2, a first-order error, so halving the step halves the error.
 * Heun and RK4 are exact for constant acceleration, leaving only rounding (well under 1e-9 m for
 * these ~100-step runs of metre-sized values).
 */
class FreeFallTest {
    private static final double G = 9.81;
    private static final double T = 1.0;
    private static final double X0 = 1.0;
    private static final double Y0 = 100.0;
    private static final double VX0 = 3.0;
    private static final double VY0 = 4.0;

    /** Runs a projectile for T seconds with sub-step {@code h}; returns {y error, x error, vy error}. */
    private static double[] projectileError(Integrator integrator, double h) {
        World world = new World(Scenes.coarse(integrator, h, 0.0, -G));
        Body ball = world.addBody(BodyDef.dynamic(Scenes.discOfMass(2.0)).withPosition(X0, Y0).withVelocity(VX0, VY0));
        int updates = (int) Math.round(T / h);
        for (int i = 0; i < updates; i++) {
            world.update();
        }
        double t = world.time();
        assertEquals(T, t, 1e-12, "simulated time n·deltaT");
        double exactY = Y0 + VY0 * t - 0.5 * G * t * t;
        double exactX = X0 + VX0 * t;
        double exactVy = VY0 - G * t;
        return new double[] {ball.positionY() - exactY, ball.positionX() - exactX, ball.velocityY() - exactVy};
    }

    @Test
    void semiImplicitEulerErrorIsFirstOrderAndMatchesItsClosedForm() {
        double h = 0.02;
        double[] coarse = projectileError(Integrator.SEMI_IMPLICIT_EULER, h);
        double[] fine = projectileError(Integrator.SEMI_IMPLICIT_EULER, h / 2);
        // Closed form of the discrete error: -g·t·h/2; rounding is ~1e-13, so 1e-9 relative is generous.
        assertEquals(-G * T * h / 2, coarse[0], 1e-9 * G * T * h);
        assertEquals(-G * T * h / 4, fine[0], 1e-9 * G * T * h);
        double ratio = coarse[0] / fine[0];
        System.out.printf("semi-implicit Euler free fall: error %.3e at h=%.3f, %.3e at h/2, ratio %.4f%n", coarse[0],
                h, fine[0], ratio);
        assertEquals(2.0, ratio, 1e-6, "first order: halving h halves the error");
        // Velocity and horizontal motion have no truncation error under constant acceleration.
        assertEquals(0.0, coarse[1], 1e-9);
        assertEquals(0.0, coarse[2], 1e-9);
    }

    @ParameterizedTest
    @EnumSource(value = Integrator.class, names = {"IMPROVED_EULER", "RK4"})
    void higherOrderIntegratorsAreExactUnderConstantAcceleration(Integrator integrator) {
        for (double h : new double[] {0.02, 0.01}) {
            double[] error = projectileError(integrator, h);
            System.out.printf("%s free fall: y error %.3e at h=%.3f%n", integrator, error[0], h);
            for (double e : error) {
                assertTrue(Math.abs(e) < 1e-9, integrator + " error " + e + " at h=" + h + " is more than rounding");
            }
        }
    }

    @Test
    void defaultConfigurationFallsAsTheClosedFormPredicts() {
        World world = new World();
        Body ball = world.addBody(BodyDef.dynamic(Scenes.discOfMass(1.0)).withPosition(0.0, Y0));
        for (int i = 0; i < 50; i++) {
            world.update();
        }
        WorldConfig c = WorldConfig.DEFAULT;
        double h = c.substepDeltaT();
        double t = 50 * c.deltaT();
        double expected = Y0 - 0.5 * G * t * t - G * t * h / 2;
        assertEquals(expected, ball.positionY(), 1e-9);
        assertEquals(-G * t, ball.velocityY(), 1e-9);
    }

    /**
     * The rotational twin of free fall: a constant programmer torque τ (re-applied before every
     * update, since a force lasts one update) gives θ = ½·(τ/I)·t² and ω = (τ/I)·t. Semi-implicit
     * Euler lags by (τ/I)·t·h/2 exactly; Heun and RK4 are exact for constant acceleration.
     */
    @ParameterizedTest
    @EnumSource(Integrator.class)
    void constantTorqueSpinsUpAsTheClosedFormPredicts(Integrator integrator) {
        double h = 0.01;
        World world = new World(Scenes.coarse(integrator, h, 0.0, 0.0));
        Body wheel = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.2)));
        double torque = 3.0;
        int updates = 100;
        // The polygon's computed centroid is within rounding of the origin, not exactly on it.
        double startX = wheel.centerOfMassX();
        double startY = wheel.centerOfMassY();
        for (int i = 0; i < updates; i++) {
            wheel.applyTorque(torque);
            world.update();
        }
        double alpha = torque / wheel.inertia();
        double t = updates * h;
        double lag = integrator == Integrator.SEMI_IMPLICIT_EULER ? alpha * t * h / 2 : 0.0;
        assertEquals(0.5 * alpha * t * t + lag, wheel.angle(), 1e-9 * alpha);
        assertEquals(alpha * t, wheel.angularVelocity(), 1e-9 * alpha);
        assertEquals(startX, wheel.centerOfMassX(), 0.0, "a pure torque does not move the centre of mass");
        assertEquals(startY, wheel.centerOfMassY(), 0.0);
    }
}
