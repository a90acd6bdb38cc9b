package crappy.simulation;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.Shape;
import crappy.world.World;
import java.util.List;

/** The quantities a collision must conserve, summed over a world's bodies, and the bodies the conservation tests throw. */
final class ConservedQuantities {
    private ConservedQuantities() {
    }

    /** A dynamic body at (x, y) moving at (vx, vy), with its density, restitution e and friction μ. */
    static Body body(World w, Shape s, double x, double y, double vx, double vy, double density, double e, double mu) {
        return w.addBody(BodyDef.dynamic(s).withPosition(x, y).withVelocity(vx, vy).withDensity(density)
                .withMaterial(e, mu));
    }

    static double momentumX(List<Body> bodies) {
        double p = 0;
        for (Body b : bodies) {
            p += b.mass() * b.velocity().x();
        }
        return p;
    }

    static double momentumY(List<Body> bodies) {
        double p = 0;
        for (Body b : bodies) {
            p += b.mass() * b.velocity().y();
        }
        return p;
    }

    static double kineticEnergy(List<Body> bodies) {
        double k = 0;
        for (Body b : bodies) {
            k += 0.5 * b.mass() * b.velocity().lengthSquared() + 0.5 * b.inertia() * b.angularVelocity() * b.angularVelocity();
        }
        return k;
    }

    /** L about the origin: Σ m·(c × v) + I·ω, c the centre of mass. */
    static double angularMomentum(List<Body> bodies) {
        double l = 0;
        for (Body b : bodies) {
            l += b.mass() * b.centerOfMass().cross(b.velocity()) + b.inertia() * b.angularVelocity();
        }
        return l;
    }

    static void run(World w, int updates) {
        for (int i = 0; i < updates; i++) {
            w.update();
        }
    }
}
