package spacetow.bench.extremes;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Sizes from 10⁻³ to 10³ in one scene: square boxes of side 0.001, 0.01, 0.1, 1, 10, 100 and 1000
 * placed side by side on one static edge, and a ball of radius 0.0005 dropped from 1 unit, under
 * gravity (0, -9.81) at the default configuration. Each must come to rest on its face: the figure
 * is its final overlap with the floor relative to its own side (for the ball, relative to its
 * diameter), and its final tilt and vertical speed.
 */
public final class Sizes {
    /** The box sides of the scene. */
    public static final double[] SIDES = {1e-3, 1e-2, 1e-1, 1, 10, 100, 1000};
    /** Radius of the dropped ball. */
    public static final double BALL_RADIUS = 5e-4;

    /** One body's figures: size, overlap / size, |angle|, |vy| at the end. */
    public record Row(String body, double size, double relativeOverlap, double tilt, double verticalSpeed) {
    }

    private Sizes() {
    }

    /** Runs the scene for {@code updates} updates; one row per box (smallest first), then the ball. */
    public static Row[] run(int updates) {
        World world = new World(WorldConfig.DEFAULT);
        world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-5000, 0), new Vec2(5000, 0), 1)));
        Body[] boxes = new Body[SIDES.length];
        double x = -3000;
        for (int i = 0; i < SIDES.length; i++) {
            double s = SIDES[i];
            x += s;
            boxes[i] = world.addBody(BodyDef.dynamic(PolygonShape.box(s / 2, s / 2)).withPosition(x, s / 2));
            x += s + 1;
        }
        Body ball = world.addBody(BodyDef.dynamic(CircleShape.of(BALL_RADIUS)).withPosition(2500, 1));
        for (int u = 0; u < updates; u++) {
            world.update();
        }
        Row[] rows = new Row[SIDES.length + 1];
        for (int i = 0; i < SIDES.length; i++) {
            Body b = boxes[i];
            rows[i] = new Row("box", SIDES[i], (SIDES[i] / 2 - b.centerOfMassY()) / SIDES[i], Math.abs(b.angle()),
                    Math.abs(b.velocityY()));
        }
        rows[SIDES.length] = new Row("ball", 2 * BALL_RADIUS, (BALL_RADIUS - ball.centerOfMassY()) / (2 * BALL_RADIUS),
                Math.abs(ball.angle()), Math.abs(ball.velocityY()));
        return rows;
    }
}
