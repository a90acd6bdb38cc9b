package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.BodyType;
import crappy.geometry.CircleShape;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.Arrays;
import java.util.List;

/**
 * Rain: 1000 circles of radius 0.5 dropped from a grid (25 columns by 40 rows, pitch 1.5, odd rows
 * shifted by half a pitch so no column stands on its own) into a static box whose inside is 40
 * wide (floor top at y = 0, walls 80 high). Quality: the deepest overlap between two circles, or a
 * circle and the box, at the end of any update.
 */
final class RainScene implements BenchScene {
    static final int COLUMNS = 25;
    static final int ROWS = 40;
    static final double RADIUS = 0.5;
    static final double PITCH = 1.5;
    static final double HALF_WIDTH = 20.0;
    static final double WALL_HEIGHT = 80.0;

    @Override
    public String name() {
        return "rain";
    }

    @Override
    public String qualityName() {
        return "max_overlap";
    }

    @Override
    public int updates() {
        return 600;
    }

    /** A static box of the container, with the scene's material. */
    private static BodyDef still(double halfWidth, double halfHeight, double x, double y) {
        return BodyDef.staticBody(PolygonShape.box(halfWidth, halfHeight))
                .withMaterial(STACKING_RESTITUTION, BodyDef.DEFAULT_FRICTION).withPosition(x, y);
    }

    @Override
    public World build(WorldConfig config) {
        World world = new World(config);
        world.addBody(still(HALF_WIDTH + 1.0, 0.5, 0.0, -0.5));
        world.addBody(still(0.5, WALL_HEIGHT / 2, -HALF_WIDTH - 0.5, WALL_HEIGHT / 2));
        world.addBody(still(0.5, WALL_HEIGHT / 2, HALF_WIDTH + 0.5, WALL_HEIGHT / 2));
        CircleShape circle = CircleShape.of(RADIUS);
        for (int row = 0; row < ROWS; row++) {
            double shift = row % 2 == 0 ? 0.0 : 0.5 * PITCH;
            for (int column = 0; column < COLUMNS; column++) {
                double x = -0.5 * (COLUMNS - 1) * PITCH + column * PITCH + shift - 0.25 * PITCH;
                double y = 2.0 + row * PITCH;
                world.addBody(BodyDef.dynamic(circle).withMaterial(STACKING_RESTITUTION, BodyDef.DEFAULT_FRICTION)
                        .withPosition(x, y));
            }
        }
        return world;
    }

    @Override
    public QualityProbe probe(World world) {
        return new OverlapProbe(world);
    }

    /** Deepest circle–circle or circle–box overlap: a sweep over the circles sorted by x. */
    private static final class OverlapProbe implements QualityProbe {
        private final World world;
        private final List<Body> circles = new ArrayList<>();
        private double[] xs = new double[0];
        private double[] ys = new double[0];
        private Integer[] order = new Integer[0];
        private double worst;

        OverlapProbe(World world) {
            this.world = world;
        }

        @Override
        public void observe() {
            if (circles.isEmpty()) {
                collectCircles();
            }
            int n = circles.size();
            for (int i = 0; i < n; i++) {
                Body c = circles.get(i);
                xs[i] = c.centerOfMassX();
                ys[i] = c.centerOfMassY();
                worst = Math.max(worst, RADIUS - ys[i]);
                worst = Math.max(worst, RADIUS - (HALF_WIDTH - Math.abs(xs[i])));
            }
            // ties broken by index, so the sweep visits pairs in one fixed order
            Arrays.sort(order, (p, q) -> xs[p] != xs[q] ? Double.compare(xs[p], xs[q]) : Integer.compare(p, q));
            for (int a = 0; a < n; a++) {
                int i = order[a];
                for (int b = a + 1; b < n; b++) {
                    int j = order[b];
                    double dx = xs[j] - xs[i];
                    if (dx >= 2 * RADIUS) {
                        break;
                    }
                    double dy = ys[j] - ys[i];
                    double d2 = dx * dx + dy * dy;
                    if (d2 < 4 * RADIUS * RADIUS) {
                        worst = Math.max(worst, 2 * RADIUS - Math.sqrt(d2));
                    }
                }
            }
        }

        private void collectCircles() {
            for (Body b : world.bodies()) {
                if (b.type() == BodyType.DYNAMIC) {
                    circles.add(b);
                }
            }
            int n = circles.size();
            xs = new double[n];
            ys = new double[n];
            order = new Integer[n];
            for (int i = 0; i < n; i++) {
                order[i] = i;
            }
        }

        @Override
        public double value() {
            return worst;
        }
    }
}
