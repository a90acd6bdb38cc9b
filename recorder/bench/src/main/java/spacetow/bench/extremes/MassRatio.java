package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Mass ratios: a heavy box resting on a light one, and a light ball hitting a heavy one.
 *
 * <p>Stack: a static ground, a unit box of density 1 on it and a unit box of density {@code ratio}
 * on that, at rest and touching, under gravity (0, -9.81). The answer is that nothing moves: the
 * figures are the deepest overlap of the top box into the bottom one and of the bottom one into
 * the ground (the solver tolerates its slop, 0.0005), and how far either box slid sideways.
 *
 * <p>Impact: no gravity, two discs of radius 0.5, the light one (density 1) at 1 unit/s head-on
 * into the heavy one (density {@code ratio}) at rest, frictionless, restitution e. Closed form:
 * v1' = (m1 - e·m2)/(m1 + m2)·v, v2' = (1 + e)·m1/(m1 + m2)·v.
 */
public final class MassRatio {
    private MassRatio() {
    }

    /** Stack figures: overlaps and sideways slide (units), maxima over the run. */
    public record StackResult(double ratio, int iterations, double topOverlap, double bottomOverlap, double slide) {
    }

    /** Impact figures: velocities after the hit against the closed form, and the momentum error. */
    public record ImpactResult(double ratio, double restitution, double lightVelocity, double lightExpected,
            double heavyVelocity, double heavyExpected, double relativeMomentumError) {
        /** Largest velocity error relative to the incoming speed (1). */
        public double velocityError() {
            return Math.max(Math.abs(lightVelocity - lightExpected), Math.abs(heavyVelocity - heavyExpected));
        }

        /** Error of the heavy ball's velocity relative to its (small) expected value. */
        public double heavyRelativeError() {
            return Math.abs(heavyVelocity - heavyExpected) / Math.abs(heavyExpected);
        }
    }

    /** Runs the stack for {@code updates} updates of the default configuration with {@code iterations}. */
    public static StackResult stack(double ratio, int iterations, int updates) {
        return stack(WorldConfig.DEFAULT.withIterations(iterations), ratio, updates);
    }

    /** Runs the stack for {@code updates} updates at {@code config}. */
    public static StackResult stack(WorldConfig config, double ratio, int updates) {
        int iterations = config.iterations();
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(5, 0.5)).withPosition(0, -0.5));
        Body light = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 0.5));
        Body heavy = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0, 1.5)
                .withDensity(ratio));
        double top = 0;
        double bottom = 0;
        double slide = 0;
        for (int u = 0; u < updates; u++) {
            world.update();
            top = Math.max(top, (light.centerOfMassY() + 0.5) - (heavy.centerOfMassY() - 0.5));
            bottom = Math.max(bottom, -(light.centerOfMassY() - 0.5));
            slide = Math.max(slide, Math.max(Math.abs(light.centerOfMassX()), Math.abs(heavy.centerOfMassX())));
        }
        return new StackResult(ratio, iterations, top, bottom, slide);
    }

    /** Runs the impact at the default configuration without gravity for 100 updates (2 s). */
    public static ImpactResult impact(double ratio, double restitution) {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        Body light = world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(-2, 0).withVelocity(1, 0)
                .withMaterial(restitution, 0));
        Body heavy = world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withDensity(ratio)
                .withMaterial(restitution, 0));
        for (int u = 0; u < 100; u++) {
            world.update();
        }
        double m1 = light.mass();
        double m2 = heavy.mass();
        double v1 = (m1 - restitution * m2) / (m1 + m2);
        double v2 = (1 + restitution) * m1 / (m1 + m2);
        double momentum = m1 * light.velocityX() + m2 * heavy.velocityX();
        return new ImpactResult(ratio, restitution, light.velocityX(), v1, heavy.velocityX(), v2,
                Math.abs(momentum - m1) / m1);
    }
}
