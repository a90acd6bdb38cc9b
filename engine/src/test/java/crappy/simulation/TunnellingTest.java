package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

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
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Small fast bodies against thin walls at the default configuration (100 iterations of 0.2 ms per
 * update): a radius-0.1 circle at 500 units/s moves its own radius every iteration, so without
 * speculative contacts it would cross a zero-thickness line. Shots come from random directions at
 * random points of the wall; the body's centre must stay on the side it started on.
 */
class TunnellingTest {
    private static final double SPEED = 500.0;

    private static void fire(Shape wall, Shape bullet, long seed) {
        Random rnd = new Random(seed);
        for (int shot = 0; shot < 100; shot++) {
            World world = new World();
            world.addBody(BodyDef.staticBody(wall).withMaterial(rnd.nextDouble(), 0.3));
            double aim = (rnd.nextDouble() - 0.5) * 1.6; // from -46° to +46° off the normal
            double x = (rnd.nextDouble() - 0.5) * 8;
            Vec2 dir = new Vec2(DMath.sin(aim), -DMath.cos(aim));
            Vec2 start = new Vec2(x, 0).minus(dir.times(3 + rnd.nextDouble()));
            Body b = world.addBody(BodyDef.dynamic(bullet).withPosition(start.x(), start.y())
                    .withAngle(rnd.nextDouble() * 6).withVelocity(dir.x() * SPEED, dir.y() * SPEED)
                    .withMaterial(rnd.nextDouble(), 0.3));
            for (int u = 0; u < 10; u++) {
                world.update();
                double y = b.centerOfMass().y();
                int s = shot;
                int step = u;
                assertTrue(y > 0, () -> bullet.kind() + " shot " + s + " passed through the " + wall.kind()
                        + " at update " + step + ": centre y = " + y);
            }
        }
    }

    @Test
    void fastSmallCircleNeverPassesAnEdge() {
        fire(new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.0), CircleShape.of(0.1), 1);
    }

    @Test
    void fastSmallCircleNeverPassesALine() {
        fire(new LineShape(new Vec2(-5, 0), new Vec2(5, 0)), CircleShape.of(0.1), 2);
    }

    @Test
    void fastSmallPolygonNeverPassesAnEdge() {
        fire(new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.0), PolygonShape.box(0.08, 0.05), 3);
    }

    @Test
    void fastSmallPolygonNeverPassesALine() {
        fire(new LineShape(new Vec2(-5, 0), new Vec2(5, 0)), PolygonShape.box(0.08, 0.05), 4);
    }
}
