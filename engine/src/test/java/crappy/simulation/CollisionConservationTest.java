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
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;
import org.junit.jupiter.api.Test;

/**
 * Two-body collisions without gravity. Impulses act equally and oppositely at one point, so linear
 * and angular momentum are conserved up to rounding (1e-9 relative leaves six orders of margin over
 * the 1e-15 observed); with e = 1 and no friction the bounce returns the approach speed, so kinetic
 * energy is kept within 1%.
 */
class CollisionConservationTest {
    private static World zeroGravity() {
        WorldConfig d = WorldConfig.DEFAULT;
        return new World(new WorldConfig(Vec2.ZERO, d.deltaT(), d.iterations(), d.substeps(), d.integrator()));
    }

    @Test
    void headOnElasticHitConservesMomentumAndEnergy() {
        World w = zeroGravity();
        body(w, CircleShape.of(0.5), -2, 0, 3, 0, 1.0, 1.0, 0.0);
        body(w, CircleShape.of(0.3), 1, 0.1, -1, 0, 3.0, 1.0, 0.0);
        w.update(); // bodies join at the first update
        double px = momentumX(w.bodies());
        double py = momentumY(w.bodies());
        double k = kineticEnergy(w.bodies());
        run(w, 100);
        assertTrue(w.bodies().get(0).velocity().x() < 2.9, "the bodies must actually have collided");
        double scale = Math.abs(px) + w.bodies().get(0).mass() * 3;
        System.out.println("head-on dp " + (momentumX(w.bodies()) - px) / scale + " dE " + (kineticEnergy(w.bodies()) / k - 1));
        assertEquals(px, momentumX(w.bodies()), 1e-9 * scale);
        assertEquals(py, momentumY(w.bodies()), 1e-9 * scale);
        assertEquals(k, kineticEnergy(w.bodies()), 0.01 * k);
    }

    @Test
    void offCentreHitConservesLinearAndAngularMomentum() {
        World w = zeroGravity();
        Body a = body(w, PolygonShape.box(0.5, 0.25), -2, 0.4, 4, 0, 1.0, 0.5, 0.6);
        Body b = body(w, PolygonShape.box(0.4, 0.4), 1, -0.3, -1, 0.5, 2.0, 0.5, 0.6);
        w.update(); // bodies join at the first update
        List<Body> bodies = w.bodies();
        double px = momentumX(bodies);
        double py = momentumY(bodies);
        double l = angularMomentum(bodies);
        run(w, 100);
        assertTrue(Math.abs(a.angularVelocity()) > 0.1 && Math.abs(b.angularVelocity()) > 0.1,
                "an off-centre hit must set both spinning: " + a.angularVelocity() + ", " + b.angularVelocity());
        double pScale = a.mass() * 4 + b.mass() * 1.2;
        double lScale = Math.abs(l) + pScale * 2;
        System.out.println("off-centre dp " + (momentumX(bodies) - px) / pScale + " dL " + (angularMomentum(bodies) - l) / lScale);
        assertEquals(px, momentumX(bodies), 1e-9 * pScale);
        assertEquals(py, momentumY(bodies), 1e-9 * pScale);
        // position correction moves bodies without changing velocities, which could shift L by
        // m·Δc × v; it is far below this (measured 1e-14)
        assertEquals(l, angularMomentum(bodies), 1e-9 * lScale);
    }
}
