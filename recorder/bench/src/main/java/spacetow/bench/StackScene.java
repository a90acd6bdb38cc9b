package spacetow.bench;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.geometry.PolygonShape;
import crappy.world.World;
import crappy.world.WorldConfig;
import java.util.ArrayList;
import java.util.List;

/**
 * Resting stack: five 1 × 1 boxes stacked exactly on a static ground (top at y = 0), 3 s. Exact: they
 * stay where they are. Error: how far the top box's centre has moved (m). Penetration: the deepest
 * overlap between a box and the one below it (or the ground), from their centres (the boxes stay
 * upright).
 */
final class StackScene implements Scenario {
    static final int BOXES = 5;

    @Override
    public String name() {
        return "stack";
    }

    @Override
    public Trial start(Setting setting) {
        World world = new World(setting.applyTo(WorldConfig.DEFAULT));
        world.addBody(BodyDef.staticBody(PolygonShape.box(5.0, 0.5)).withPosition(0.0, -0.5));
        List<Body> boxes = new ArrayList<>();
        for (int i = 0; i < BOXES; i++) {
            boxes.add(world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0.0, 0.5 + i)));
        }
        Body top = boxes.get(BOXES - 1);
        return new ClosedFormTrial(world, 3.0) {
            private double deepest;

            @Override
            void observe(double t) {
                double below = 0.0;
                for (Body b : boxes) {
                    deepest = Math.max(deepest, below - (b.positionY() - 0.5));
                    below = b.positionY() + 0.5;
                }
            }

            @Override
            double error() {
                return Math.sqrt(square(top.positionX()) + square(top.positionY() - (BOXES - 0.5)));
            }

            @Override
            double penetration() {
                return deepest;
            }
        };
    }
}
