package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import org.junit.jupiter.api.Test;

/** Edges are one-way walls, lines two-way walls, and polygons rest on both by their faces. */
class WallTest {
    private static World zeroGravity() {
        WorldConfig d = WorldConfig.DEFAULT;
        return new World(new WorldConfig(Vec2.ZERO, d.deltaT(), d.iterations(), d.substeps(), d.integrator()));
    }

    private static Body shoot(World w, Shape wall, double vy) {
        w.addBody(BodyDef.staticBody(wall).withMaterial(1.0, 0.0));
        double y = vy > 0 ? -1 : 1;
        return w.addBody(BodyDef.dynamic(CircleShape.of(0.2)).withPosition(0, y).withVelocity(0, vy)
                .withMaterial(1.0, 0.0));
    }

    private static void run(World w, int updates) {
        for (int i = 0; i < updates; i++) {
            w.update();
        }
    }

    @Test
    void edgeStopsBallsFromTheFrontAndLetsThemThroughFromBehind() {
        EdgeShape floor = new EdgeShape(new Vec2(-5, 0), new Vec2(5, 0), 0.1);
        World front = zeroGravity();
        Body down = shoot(front, floor, -5);
        run(front, 50);
        assertTrue(down.position().y() > 0.2 - 1e-3, "from the front the ball bounces, at " + down.position());
        assertEquals(5.0, down.velocity().y(), 1e-9, "elastic bounce from a static wall reverses the velocity");
        World behind = zeroGravity();
        Body up = shoot(behind, floor, 5);
        run(behind, 50);
        assertTrue(up.position().y() > 3, "from behind the ball passes the one-way wall, at " + up.position());
        assertEquals(5.0, up.velocity().y(), 1e-12);
    }

    @Test
    void lineStopsBallsFromBothSides() {
        LineShape line = new LineShape(new Vec2(-5, 0), new Vec2(5, 0));
        World above = zeroGravity();
        Body down = shoot(above, line, -5);
        run(above, 50);
        assertTrue(down.position().y() > 0.2 - 1e-3);
        assertEquals(5.0, down.velocity().y(), 1e-9);
        World below = zeroGravity();
        Body up = shoot(below, line, 5);
        run(below, 50);
        assertTrue(up.position().y() < -0.2 + 1e-3, "the line is solid from below too, at " + up.position());
        assertEquals(-5.0, up.velocity().y(), 1e-9);
    }

    /** A level floor built from many short edges: a box slides across the seams without catching on them. */
    @Test
    void boxSlidesOverSeamsBetweenEdgesWithoutCatching() {
        World w = new World();
        for (int i = -10; i < 10; i++) {
            w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(i, 0), new Vec2(i + 1, 0), 0.2)).withMaterial(0, 0));
        }
        Body box = w.addBody(BodyDef.dynamic(PolygonShape.box(0.3, 0.2)).withPosition(-9, 0.2).withVelocity(3, 0)
                .withMaterial(0, 0));
        double lowest = Double.POSITIVE_INFINITY;
        double highest = Double.NEGATIVE_INFINITY;
        for (int u = 0; u < 250; u++) {
            w.update();
            lowest = Math.min(lowest, box.position().y());
            highest = Math.max(highest, box.position().y());
        }
        assertEquals(6.0, box.position().x(), 0.01, "frictionless: 5 s at 3 m/s");
        assertEquals(3.0, box.velocity().x(), 1e-6, "no seam took any speed");
        assertTrue(highest - lowest < 1e-3, "no bump at the seams: height varied by " + (highest - lowest));
        assertEquals(0.0, box.angle(), 1e-6);
    }

    /** Over a ridge (a convex joint) the end circles stay: a ball rolls over the top without sinking into it. */
    @Test
    void ballRollsOverARidgeWithoutSinking() {
        World w = new World();
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-4, -0.4), new Vec2(0, 0), 0.3)).withMaterial(0, 0.8));
        w.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(0, 0), new Vec2(4, -0.4), 0.3)).withMaterial(0, 0.8));
        double r = 0.25;
        Body ball = w.addBody(BodyDef.dynamic(CircleShape.of(r)).withPosition(-2, -0.2 + r * 1.01).withVelocity(3, 0.3)
                .withMaterial(0, 0.8));
        double worst = 0;
        for (int u = 0; u < 150; u++) {
            w.update();
            worst = Math.max(worst, r - ball.position().length());
        }
        assertTrue(ball.position().x() > 2, "the ball rolled over the top, at " + ball.position());
        assertTrue(worst < 0.01 * r, "the ball sank into the ridge by " + worst);
    }

    @Test
    void boxRestsFlatOnALine() {
        World w = new World();
        w.addBody(BodyDef.staticBody(new LineShape(new Vec2(-5, 0), new Vec2(5, 0))));
        Body box = w.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.25)).withPosition(1, 0.4).withAngle(0.2)
                .withMaterial(0.0, 0.5));
        run(w, 200);
        assertEquals(0.0, box.angle(), 1e-6, "the box turns onto its face");
        assertEquals(0.25, box.position().y(), 1e-3);
    }
}
