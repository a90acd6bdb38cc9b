package crappy.simulation;

import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.DMath;
import crappy.math.Transform;
import crappy.math.Vec2;
import crappy.world.World;
import java.util.ArrayList;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

/**
 * Acute corners: with velocity overwrites, one wall of a V could push a body through
 * the other. Circles and polygons are dropped into V-shaped static edges with openings from 20° to
 * 80°; none may end outside the V or overlapping a wall by more than 1% of its size.
 */
class VDropTest {
    private static final double ARM = 4.0;
    /** 1.5 s: every drop reaches the bottom of the V (the highest falls 3.6 m in under 0.9 s). */
    private static final int UPDATES = 75;

    /** Signed distance of world point p in front of the edge's face line (positive = inside the V). */
    private static double inFront(EdgeShape e, Vec2 p) {
        return p.minus(e.start()).dot(e.normal());
    }

    /** How far {@code body} reaches behind the face of {@code e} (0 when it does not). */
    static double overlap(Body body, EdgeShape e) {
        Transform t = body.transform();
        if (body.shape() instanceof CircleShape c) {
            Vec2 centre = t.apply(c.center());
            return Math.max(0, c.radius() - inFront(e, centre));
        }
        double worst = 0;
        for (Vec2 v : ((PolygonShape) body.shape()).vertices()) {
            worst = Math.max(worst, -inFront(e, t.apply(v)));
        }
        return worst;
    }

    static Shape randomShape(Random rnd, double size) {
        switch (rnd.nextInt(3)) {
            case 0:
                return CircleShape.of(size / 2);
            case 1:
                return PolygonShape.box(size / 2, size / 2 * (0.4 + 0.6 * rnd.nextDouble()));
            default:
                List<Vec2> vs = new ArrayList<>();
                int n = 3 + rnd.nextInt(4);
                for (int i = 0; i < n; i++) {
                    vs.add(Vec2.fromAngle(DMath.TWO_PI * (i + 0.3 * rnd.nextDouble()) / n).times(size / 2));
                }
                return PolygonShape.of(vs);
        }
    }

    @Test
    void thousandRandomDropsStayInsideTheVee() {
        Random rnd = new Random(20_261_213L);
        double worstRatio = 0;
        double worstInFlight = 0;
        for (int drop = 0; drop < 1000; drop++) {
            double opening = DMath.PI / 180 * (20 + 60 * rnd.nextDouble());
            double half = opening / 2;
            Vec2 leftTop = new Vec2(-ARM * DMath.sin(half), ARM * DMath.cos(half));
            Vec2 rightTop = new Vec2(ARM * DMath.sin(half), ARM * DMath.cos(half));
            EdgeShape left = new EdgeShape(leftTop, Vec2.ZERO, 0.3);
            EdgeShape right = new EdgeShape(Vec2.ZERO, rightTop, 0.3);
            World world = new World();
            world.addBody(BodyDef.staticBody(left).withMaterial(0.0, 0.3));
            world.addBody(BodyDef.staticBody(right).withMaterial(0.0, 0.3));
            double size = 0.1 + 0.5 * rnd.nextDouble();
            Shape shape = randomShape(rnd, size);
            double y = ARM * DMath.cos(half) * (0.6 + 0.3 * rnd.nextDouble());
            double x = (rnd.nextDouble() - 0.5) * 0.5 * y * DMath.tan(half);
            Body body = world.addBody(BodyDef.dynamic(shape).withPosition(x, y).withAngle(rnd.nextDouble() * 6)
                    .withVelocity(rnd.nextDouble() - 0.5, -2 * rnd.nextDouble())
                    .withMaterial(0.6 * rnd.nextDouble(), rnd.nextDouble()));
            double worst = 0;
            for (int u = 0; u < UPDATES; u++) {
                world.update();
                worst = Math.max(worst, Math.max(overlap(body, left), overlap(body, right)));
            }
            Vec2 c = body.centerOfMass();
            int d = drop;
            assertTrue(inFront(left, c) > 0 && inFront(right, c) > 0,
                    () -> "drop " + d + ": body escaped the V, centre at " + c);
            double endOverlap = Math.max(overlap(body, left), overlap(body, right));
            double ratio = endOverlap / size;
            worstRatio = Math.max(worstRatio, ratio);
            worstInFlight = Math.max(worstInFlight, worst / size);
            assertTrue(ratio < 0.01, () -> "drop " + d + ": " + body.shape().kind() + " of size " + size + " at "
                    + c + " overlaps a wall by " + endOverlap);
        }
        System.out.println("V drops: worst overlap / size at the end " + worstRatio + ", during the fall " + worstInFlight);
    }
}
