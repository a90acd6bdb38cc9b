package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;
import static crappy.simulation.ConservedQuantities.angularMomentum;
import static crappy.simulation.ConservedQuantities.body;
import static crappy.simulation.ConservedQuantities.kineticEnergy;
import static crappy.simulation.ConservedQuantities.momentumX;
import static crappy.simulation.ConservedQuantities.momentumY;
import static crappy.simulation.ConservedQuantities.run;

import crappy.dynamics.Body;
import crappy.dynamics.ImpulseTiming;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Two-body collisions without gravity with {@link ImpulseTiming#THIS_ITERATION} at coarse
 * settings (1 and 2 iterations per update, deltaT 1/60 and 0.02, RK4 and semi-implicit Euler).
 *
 * <p>Linear momentum: each impulse acts equally and oppositely, and moving the bodies by Δv·f·H
 * changes no velocity, so it is kept to rounding (1e-9 relative, as at the default settings).
 *
 * <p>Kinetic energy with e = 1 and no friction: the bounce returns the normal approach speed, so
 * the energy is kept to rounding; 1e-9 relative.
 *
 * <p>Angular momentum about the origin, L = Σ m·c × v + I·ω: the impulses keep it (they act at
 * one point), but moving the centres by Δc = Δv·f·H while they carry the new velocities v adds
 * Σ m·Δc × v = f·H·Σ Δp × v, at most f·H·|Δp|·|v_B − v_A| for a pair, |Δp| the momentum one body
 * gained; position correction (positions only) adds the same kind of term for the overlap it
 * removes, at most m·(overlap)·|v_B − v_A|. The bound asserted is the sum of both, with the
 * overlap taken as one iteration's closing travel.
 */
class ThisIterationConservationTest {
    private static WorldConfig zeroGravity(WorldConfig c) {
        return c.withGravity(0, 0);
    }

    @Test
    void headOnElasticHitKeepsMomentumAndKineticEnergy() {
        for (WorldConfig config : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
            World w = new World(zeroGravity(config));
            Body a = body(w, CircleShape.of(0.5), -2, 0, 3, 0, 1.0, 1.0, 0.0);
            body(w, CircleShape.of(0.3), 1, 0.1, -1, 0, 3.0, 1.0, 0.0);
            w.update(); // bodies join at the first update
            List<Body> bodies = w.bodies();
            double px = momentumX(bodies);
            double py = momentumY(bodies);
            double k = kineticEnergy(bodies);
            run(w, 100);
            assertTrue(a.velocity().x() < 2.9, "the bodies must actually have collided");
            double scale = Math.abs(px) + a.mass() * 3;
            double dp = (momentumX(bodies) - px) / scale;
            double dk = kineticEnergy(bodies) / k - 1;
            System.out.printf("head-on e=1 %s: dp %.1e dE %.1e%n", CoarseSettings.label(config), dp, dk);
            assertEquals(px, momentumX(bodies), 1e-9 * scale, CoarseSettings.label(config));
            assertEquals(py, momentumY(bodies), 1e-9 * scale, CoarseSettings.label(config));
            assertEquals(k, kineticEnergy(bodies), 1e-9 * k, CoarseSettings.label(config));
        }
    }

    @Test
    void offCentreHitKeepsLinearMomentumAndAngularMomentumWithinTheDisplacementBound() {
        for (WorldConfig config : CoarseSettings.grid(ImpulseTiming.THIS_ITERATION, 1, 2)) {
            World w = new World(zeroGravity(config));
            Body a = body(w, PolygonShape.box(0.5, 0.25), -2, 0.4, 4, 0, 1.0, 0.5, 0.6);
            Body b = body(w, PolygonShape.box(0.4, 0.4), 1, -0.3, -1, 0.5, 2.0, 0.5, 0.6);
            w.update();
            List<Body> bodies = w.bodies();
            double px = momentumX(bodies);
            double py = momentumY(bodies);
            double l = angularMomentum(bodies);
            Vec2 pa = a.velocity().times(a.mass());
            double closing = a.velocity().minus(b.velocity()).length();
            run(w, 100);
            assertTrue(Math.abs(a.angularVelocity()) > 0.1 && Math.abs(b.angularVelocity()) > 0.1,
                    "an off-centre hit must set both spinning");
            double pScale = a.mass() * 4 + b.mass() * 1.2;
            double gained = a.velocity().times(a.mass()).minus(pa).length();
            double h = config.iterationDeltaT();
            double bound = config.constantAccelerationFraction() * h * gained * closing
                    + Math.max(a.mass(), b.mass()) * closing * h * closing;
            double dl = angularMomentum(bodies) - l;
            System.out.printf("off-centre %s: dp %.1e dL %.2e (bound %.2e)%n", CoarseSettings.label(config),
                    (momentumX(bodies) - px) / pScale, dl, bound);
            assertEquals(px, momentumX(bodies), 1e-9 * pScale, CoarseSettings.label(config));
            assertEquals(py, momentumY(bodies), 1e-9 * pScale, CoarseSettings.label(config));
            assertTrue(Math.abs(dl) <= bound, CoarseSettings.label(config) + ": L changed by " + dl + ", bound " + bound);
        }
    }
}
