package crappy.simulation;

import static crappy.simulation.ConservedQuantities.angularMomentum;
import static crappy.simulation.ConservedQuantities.body;
import static crappy.simulation.ConservedQuantities.kineticEnergy;
import static crappy.simulation.ConservedQuantities.momentumX;
import static crappy.simulation.ConservedQuantities.momentumY;
import static crappy.simulation.ConservedQuantities.run;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import java.util.stream.Stream;
import org.junit.jupiter.api.Named;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;

/**
 * Two-body collisions without gravity, at the default configuration and with
 * {@link ImpulseTiming#THIS_ITERATION} at the coarse settings ({@link CoarseSettings}: 1 and 2
 * iterations per update, deltaT 1/60 and 0.02, RK4 and semi-implicit Euler).
 *
 * <p>Linear momentum: each impulse acts equally and oppositely, and moving the bodies by Δv·f·H
 * (same-iteration timing) changes no velocity, so it is kept to rounding: 1e-9 relative leaves six
 * orders of margin over the 1e-15 observed.
 *
 * <p>Kinetic energy with e = 1 and no friction: the bounce returns the approach speed. At the
 * default configuration within 1%; at the coarse settings the bounce returns the normal approach
 * speed exactly, so the energy is kept to rounding, 1e-9 relative.
 *
 * <p>Angular momentum about the origin, L = Σ m·c × v + I·ω: the impulses keep it (they act at one
 * point). At the default configuration position correction (positions only) could shift L by
 * m·Δc × v, far below 1e-9 relative (measured 1e-14). At the coarse settings, moving the centres by
 * Δc = Δv·f·H while they carry the new velocities v adds Σ m·Δc × v = f·H·Σ Δp × v, at most
 * f·H·|Δp|·|v_B − v_A| for a pair, |Δp| the momentum one body gained; position correction adds the
 * same kind of term for the overlap it removes, at most m·(overlap)·|v_B − v_A|. The bound asserted
 * there is the sum of both, with the overlap taken as one iteration's closing travel.
 */
class CollisionConservationTest {
    /** The default configuration, then the coarse settings with same-iteration impulses; gravity is switched off in the test. */
    static Stream<Named<WorldConfig>> settings() {
        return Stream.concat(Stream.of(WorldConfig.DEFAULT),
                CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2).stream()).map(CoarseSettings::named);
    }

    private static World zeroGravity(WorldConfig config) {
        return new World(config.withGravity(0, 0));
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void headOnElasticHitConservesMomentumAndEnergy(WorldConfig config) {
        World w = zeroGravity(config);
        Body a = body(w, CircleShape.of(0.5), -2, 0, 3, 0, 1.0, 1.0, 0.0);
        body(w, CircleShape.of(0.3), 1, 0.1, -1, 0, 3.0, 1.0, 0.0);
        w.update(); // bodies join at the first update
        List<Body> bodies = w.bodies();
        double px = momentumX(bodies);
        double py = momentumY(bodies);
        double k = kineticEnergy(bodies);
        run(w, 100);
        String where = CoarseSettings.label(config);
        assertTrue(a.velocity().x() < 2.9, "the bodies must actually have collided");
        double scale = Math.abs(px) + a.mass() * 3;
        System.out.printf("head-on e=1 %s: dp %.1e dE %.1e%n", where, (momentumX(bodies) - px) / scale,
                kineticEnergy(bodies) / k - 1);
        assertEquals(px, momentumX(bodies), 1e-9 * scale, where);
        assertEquals(py, momentumY(bodies), 1e-9 * scale, where);
        double energyTolerance = CoarseSettings.isDefault(config) ? 0.01 : 1e-9;
        assertEquals(k, kineticEnergy(bodies), energyTolerance * k, where);
    }

    @ParameterizedTest(name = "{0}")
    @MethodSource("settings")
    void offCentreHitConservesLinearAndAngularMomentum(WorldConfig config) {
        World w = zeroGravity(config);
        Body a = body(w, PolygonShape.box(0.5, 0.25), -2, 0.4, 4, 0, 1.0, 0.5, 0.6);
        Body b = body(w, PolygonShape.box(0.4, 0.4), 1, -0.3, -1, 0.5, 2.0, 0.5, 0.6);
        w.update(); // bodies join at the first update
        List<Body> bodies = w.bodies();
        double px = momentumX(bodies);
        double py = momentumY(bodies);
        double l = angularMomentum(bodies);
        Vec2 pa = a.velocity().times(a.mass());
        double closing = a.velocity().minus(b.velocity()).length();
        run(w, 100);
        String where = CoarseSettings.label(config);
        assertTrue(Math.abs(a.angularVelocity()) > 0.1 && Math.abs(b.angularVelocity()) > 0.1,
                where + ": an off-centre hit must set both spinning: " + a.angularVelocity() + ", " + b.angularVelocity());
        double pScale = a.mass() * 4 + b.mass() * 1.2;
        double dl = angularMomentum(bodies) - l;
        System.out.printf("off-centre %s: dp %.1e dL %.2e%n", where, (momentumX(bodies) - px) / pScale, dl);
        assertEquals(px, momentumX(bodies), 1e-9 * pScale, where);
        assertEquals(py, momentumY(bodies), 1e-9 * pScale, where);
        if (CoarseSettings.isDefault(config)) {
            double lScale = Math.abs(l) + pScale * 2;
            assertEquals(l, angularMomentum(bodies), 1e-9 * lScale, where);
            return;
        }
        double gained = a.velocity().times(a.mass()).minus(pa).length();
        double h = config.iterationDeltaT();
        double bound = config.constantAccelerationFraction() * h * gained * closing
                + Math.max(a.mass(), b.mass()) * closing * h * closing;
        assertTrue(Math.abs(dl) <= bound, where + ": L changed by " + dl + ", bound " + bound);
    }
}
