package spacetow.level;

import crappy.geometry.MassProperties;
import crappy.math.Vec2;
import spacetow.input.Echo;

/**
 * Checks what a moving body's fields imply before the engine sees it: its mass, moment of inertia
 * and kinetic energy must be finite numbers (the solver divides by mass and inertia, and sums
 * energies). Each field can be fine on its own ({@code "density": 1e308} is a finite number) and
 * still overflow in the product, which would otherwise surface as an engine failure with no place
 * in the file. The error names the field that carries the blame: density when it was given,
 * otherwise the shape; the velocity for an overflowing energy.
 */
final class DerivedQuantities {
    private DerivedQuantities() {
    }

    static void check(Fields f, ShapeDef shape, double density, Vec2 velocity, double angularVelocity) {
        String cause = f.has("density") ? "density" : "shape";
        MassProperties mass;
        try {
            mass = EngineDefs.shape(shape).massProperties(density);
        } catch (IllegalArgumentException e) {
            String given = f.has("density") ? f.pathOf("density") + " " + Echo.cut(f.written("density"))
                    : "the default density 1 and " + f.pathOf("shape");
            throw f.fail(cause, given + " gives a mass or moment of inertia that is not a finite number, expected both"
                    + " below " + Double.MAX_VALUE + " (a smaller density or shape)");
        }
        // Finite: the inertia about the origin is, and the parallel-axis shift only subtracts from it.
        double inertia = mass.inertiaAboutCentroid();
        double linear = 0.5 * mass.mass() * velocity.lengthSquared();
        double angular = 0.5 * inertia * angularVelocity * angularVelocity;
        if (!Double.isFinite(linear) || !Double.isFinite(linear + angular)) {
            String field = Double.isFinite(linear) ? "angularVelocity" : "velocity";
            throw f.fail(f.has(field) ? field : cause, f.pathOf(field) + " gives a kinetic energy that is not a finite"
                    + " number with mass " + mass.mass() + ", expected a finite one (a smaller speed or mass)");
        }
    }
}
