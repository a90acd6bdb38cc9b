package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.EdgeShape;
import crappy.geometry.PolygonShape;
import crappy.math.DMath;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.List;

/**
 * Cave: one triangular ship of mass 1 bouncing inside a closed cave of 200 static one-way edges.
 * The cave outline is an ellipse of 100 × 60 units with a radial ripple of ±4 % (9 bumps), walked
 * anticlockwise so every edge faces inwards. The ship starts at the centre moving at (12, 7) m/s
 * and spinning at 1 rad/s; restitution 1 and friction 0.1, so it keeps bouncing for the whole
 * 6000 updates. Quality: the deepest penetration of the ship into the cave at the end of any update
 * (a ship vertex behind an edge's face, within its depth; or a cave vertex inside the ship).
 */
final class CaveScene implements BenchScene {
    static final int EDGES = 200;
    static final double HALF_WIDTH = 50.0;
    static final double HALF_HEIGHT = 30.0;
    static final double EDGE_DEPTH = 2.0;
    static final List<Vec2> SHIP = List.of(new Vec2(0.0, 0.9), new Vec2(-0.6, -0.45), new Vec2(0.6, -0.45));
    /** Triangle area 0.81, so density 1/0.81 gives mass 1. */
    static final double SHIP_DENSITY = 1.0 / 0.81;

    private final Vec2[] outline = outline();

    @Override
    public String name() {
        return "cave";
    }

    @Override
    public String qualityName() {
        return "max_penetration";
    }

    @Override
    public int updates() {
        return 6000;
    }

    private static Vec2[] outline() {
        Vec2[] points = new Vec2[EDGES];
        for (int k = 0; k < EDGES; k++) {
            double t = DMath.TWO_PI * k / EDGES;
            double ripple = 1.0 + 0.04 * DMath.sin(9.0 * t);
            points[k] = new Vec2(HALF_WIDTH * ripple * DMath.cos(t), HALF_HEIGHT * ripple * DMath.sin(t));
        }
        return points;
    }

    @Override
    public World build(WorldConfig config) {
        World world = new World(config);
        for (int k = 0; k < EDGES; k++) {
            world.addBody(BodyDef.staticBody(new EdgeShape(outline[k], outline[(k + 1) % EDGES], EDGE_DEPTH)));
        }
        world.addBody(BodyDef.dynamic(PolygonShape.of(SHIP)).withDensity(SHIP_DENSITY).withVelocity(12.0, 7.0)
                .withAngularVelocity(1.0).withMaterial(1.0, 0.1));
        return world;
    }

    @Override
    public QualityProbe probe(World world) {
        return new PenetrationProbe(world, outline);
    }

    /** Deepest penetration between the ship triangle and the cave outline. */
    private static final class PenetrationProbe implements QualityProbe {
        private final World world;
        private final Vec2[] outline;
        private final double[] sx = new double[3];
        private final double[] sy = new double[3];
        private double worst;

        PenetrationProbe(World world, Vec2[] outline) {
            this.world = world;
            this.outline = outline;
        }

        @Override
        public void observe() {
            Body ship = world.bodies().get(world.bodies().size() - 1);
            double c = ship.angleCos();
            double s = ship.angleSin();
            for (int i = 0; i < 3; i++) {
                Vec2 v = SHIP.get(i);
                sx[i] = ship.positionX() + c * v.x() - s * v.y();
                sy[i] = ship.positionY() + s * v.x() + c * v.y();
            }
            for (int k = 0; k < EDGES; k++) {
                Vec2 a = outline[k];
                Vec2 b = outline[(k + 1) % EDGES];
                for (int i = 0; i < 3; i++) {
                    worst = Math.max(worst, behindEdge(a, b, sx[i], sy[i]));
                }
                worst = Math.max(worst, insideShip(a.x(), a.y()));
            }
        }

        /** How far (x, y) is behind the face of edge a→b (its inward normal is the direction turned anticlockwise). */
        private static double behindEdge(Vec2 a, Vec2 b, double x, double y) {
            double ex = b.x() - a.x();
            double ey = b.y() - a.y();
            double len = Math.sqrt(ex * ex + ey * ey);
            double along = ((x - a.x()) * ex + (y - a.y()) * ey) / len;
            double depth = -((x - a.x()) * -ey + (y - a.y()) * ex) / len;
            return along >= 0.0 && along <= len && depth > 0.0 && depth <= EDGE_DEPTH ? depth : 0.0;
        }

        /** Distance from (x, y) to the nearest side of the (anticlockwise) ship triangle when inside it, else 0. */
        private double insideShip(double x, double y) {
            double inside = Double.POSITIVE_INFINITY;
            for (int i = 0; i < 3; i++) {
                int j = (i + 1) % 3;
                double ex = sx[j] - sx[i];
                double ey = sy[j] - sy[i];
                double d = ((x - sx[i]) * -ey + (y - sy[i]) * ex) / Math.sqrt(ex * ex + ey * ey);
                inside = Math.min(inside, d);
            }
            return Math.max(0.0, inside);
        }

        @Override
        public double value() {
            return worst;
        }
    }
}
