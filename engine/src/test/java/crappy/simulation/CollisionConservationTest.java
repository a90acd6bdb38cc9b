package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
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

    private static Body body(World w, Shape s, double x, double y, double vx, double vy, double density, double e,
            double mu) {
        return w.addBody(BodyDef.dynamic(s).withPosition(x, y).withVelocity(vx, vy).withDensity(density)
                .withMaterial(e, mu));
    }

    private static double momentumX(List<Body> bodies) {
        double p = 0;
        for (Body b : bodies) {
            p += b.mass() * b.velocity().x();
        }
        return p;
    }

    private static double momentumY(List<Body> bodies) {
        double p = 0;
        for (Body b : bodies) {
            p += b.mass() * b.velocity().y();
        }
        return p;
    }

    private static double energy(List<Body> bodies) {
        double k = 0;
        for (Body b : bodies) {
            k += 0.5 * b.mass() * b.velocity().lengthSquared() + 0.5 * b.inertia() * b.angularVelocity() * b.angularVelocity();
        }
        return k;
    }

    /** L about the origin: Σ m·(c × v) + I·ω, c the centre of mass. */
    private static double angularMomentum(List<Body> bodies) {
        double l = 0;
        for (Body b : bodies) {
            l += b.mass() * b.centerOfMass().cross(b.velocity()) + b.inertia() * b.angularVelocity();
        }
        return l;
    }

    private static void run(World w, int updates) {
        for (int i = 0; i < updates; i++) {
            w.update();
        }
    }

    @Test
    void headOnElasticHitConservesMomentumAndEnergy() {
        World w = zeroGravity();
        body(w, CircleShape.of(0.5), -2, 0, 3, 0, 1.0, 1.0, 0.0);
        body(w, CircleShape.of(0.3), 1, 0.1, -1, 0, 3.0, 1.0, 0.0);
        w.update(); // bodies join at the first update
        double px = momentumX(w.bodies());
        double py = momentumY(w.bodies());
        double k = energy(w.bodies());
        run(w, 100);
        assertTrue(w.bodies().get(0).velocity().x() < 2.9, "the bodies must actually have collided");
        double scale = Math.abs(px) + w.bodies().get(0).mass() * 3;
        System.out.println("head-on dp " + (momentumX(w.bodies()) - px) / scale + " dE " + (energy(w.bodies()) / k - 1));
        assertEquals(px, momentumX(w.bodies()), 1e-9 * scale);
        assertEquals(py, momentumY(w.bodies()), 1e-9 * scale);
        assertEquals(k, energy(w.bodies()), 0.01 * k);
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
