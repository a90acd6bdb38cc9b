package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.SplittableRandom;

/**
 * Small fast bodies against thin walls: a circle of radius 0.01 or a 0.02 × 0.01 box, shot at a
 * zero-thickness edge or line from (-5, 0) to (5, 0) at a given speed, no gravity, from random
 * directions up to 46° off the normal at random points of the wall, with random spin-free
 * orientation and restitution (seeded, so runs repeat). A shot tunnels when its centre crosses
 * the wall itself: the straight path of the centre over one iteration passes from above the wall
 * to on or below it at a point between its ends. (A shot deflected along the wall that slides off
 * an end and then sinks below the wall's line has not passed through it.) To see every iteration,
 * each 0.02 s update of {@code iterations} iterations is run as that many updates of one iteration
 * of 0.02/{@code iterations} s, which is the same computation: the same sub-step, the same
 * collision stages in the same order, and no user forces or queued changes to latch.
 *
 * <p>Each shot starts 50 to 100 units away along its path, more than one iteration's travel at
 * every speed measured, so the wall is in reach of the speculative contact before the body can
 * cross it (a body placed closer to a wall than one iteration's travel is caught only from its
 * second iteration on, because the first integration happens before the first collision check).
 */
public final class FastBodies {
    /** Bullet shapes. */
    public enum Bullet {
        CIRCLE, BOX;

        Shape shape() {
            return this == CIRCLE ? CircleShape.of(0.01) : PolygonShape.box(0.01, 0.005);
        }
    }

    /** Wall shapes. */
    public enum Wall {
        EDGE, LINE;

        Shape shape() {
            return this == EDGE ? new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.0)
                    : new LineShape(new Vec2(-5, 0), new Vec2(5, 0));
        }
    }

    /** How many of {@code shots} tunnelled, and the travel per iteration relative to the bullet's size (0.02). */
    public record Result(Bullet bullet, Wall wall, double speed, int iterations, int shots, int tunnelled,
            double travelPerIterationOverSize) {
    }

    private FastBodies() {
    }

    /** Fires {@code shots} shots at {@code speed} with {@code iterations} per 0.02 s update. */
    public static Result fire(Bullet bullet, Wall wall, double speed, int iterations, int shots, long seed) {
        WorldConfig config = WorldConfig.DEFAULT.withGravity(0, 0).withIterations(iterations);
        WorldConfig oneIteration = config.withIterations(1).withDeltaT(config.iterationDeltaT());
        SplittableRandom rnd = new SplittableRandom(seed);
        int tunnelled = 0;
        int steps = (int) Math.ceil(150.0 / (speed * oneIteration.deltaT())) + 1;
        for (int shot = 0; shot < shots; shot++) {
            World world = new World(oneIteration);
            world.addBody(BodyDef.staticBody(wall.shape()).withMaterial(rnd.nextDouble(), 0.3));
            double aim = (rnd.nextDouble() - 0.5) * 1.6;
            double x = (rnd.nextDouble() - 0.5) * 8;
            Vec2 dir = new Vec2(DMath.sin(aim), -DMath.cos(aim));
            Vec2 start = new Vec2(x, 0).minus(dir.times(50 * (1 + rnd.nextDouble())));
            Body b = world.addBody(BodyDef.dynamic(bullet.shape()).withPosition(start.x(), start.y())
                    .withAngle(rnd.nextDouble() * 6).withVelocity(dir.x() * speed, dir.y() * speed)
                    .withMaterial(rnd.nextDouble(), 0.3));
            if (passes(world, b, steps)) {
                tunnelled++;
            }
        }
        return new Result(bullet, wall, speed, iterations, shots, tunnelled, speed * config.iterationDeltaT() / 0.02);
    }

    /** True when the centre's path over some iteration crosses the wall between its ends (x in [-5, 5]). */
    private static boolean passes(World world, Body b, int steps) {
        double px = b.centerOfMassX();
        double py = b.centerOfMassY();
        for (int u = 0; u < steps; u++) {
            world.update();
            double cx = b.centerOfMassX();
            double cy = b.centerOfMassY();
            if (py > 0 && !(cy > 0) && Math.abs(px + (cx - px) * (py / (py - cy))) <= 5) {
                return true;
            }
            px = cx;
            py = cy;
        }
        return false;
    }
}
