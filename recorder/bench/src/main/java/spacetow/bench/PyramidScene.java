package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;

/**
 * Pyramid: 20 rows of 1×1 boxes (20 at the bottom, 1 at the top, 210 in all) standing on a static
 * ground whose top is y = 0. Boxes of a row are 1.125 apart (gaps of 0.125) and each row rests
 * exactly on the one below, centred on the gaps. Quality: the top box's drift, the distance its
 * centre has moved from where it started, at the end of the run.
 */
final class PyramidScene implements BenchScene {
    static final int ROWS = 20;
    static final double HALF_SIZE = 0.5;
    static final double PITCH = 1.125;

    @Override
    public String name() {
        return "pyramid";
    }

    @Override
    public String qualityName() {
        return "top_drift";
    }

    @Override
    public int updates() {
        return 600;
    }

    @Override
    public World build(WorldConfig config) {
        World world = new World(config);
        world.addBody(BodyDef.staticBody(PolygonShape.box(40.0, 0.5))
                .withMaterial(STACKING_RESTITUTION, BodyDef.DEFAULT_FRICTION).withPosition(0.0, -0.5));
        PolygonShape box = PolygonShape.box(HALF_SIZE, HALF_SIZE);
        for (int row = 0; row < ROWS; row++) {
            int count = ROWS - row;
            for (int i = 0; i < count; i++) {
                double x = (i - 0.5 * (count - 1)) * PITCH;
                world.addBody(BodyDef.dynamic(box).withMaterial(STACKING_RESTITUTION, BodyDef.DEFAULT_FRICTION)
                        .withPosition(x, HALF_SIZE + row * 2 * HALF_SIZE));
            }
        }
        return world;
    }

    /** The top box's start: the last body created, on the centre line, on top of row 19. */
    static double topStartY() {
        return HALF_SIZE + (ROWS - 1) * 2 * HALF_SIZE;
    }

    @Override
    public QualityProbe probe(World world) {
        return new QualityProbe() {
            private double drift;

            @Override
            public void observe() {
                Body top = world.bodies().get(world.bodies().size() - 1);
                double dx = top.centerOfMassX();
                double dy = top.centerOfMassY() - topStartY();
                drift = Math.sqrt(dx * dx + dy * dy);
            }

            @Override
            public double value() {
                return drift;
            }
        };
    }
}
