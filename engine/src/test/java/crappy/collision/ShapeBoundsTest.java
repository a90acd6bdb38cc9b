package crappy.collision;

import static org.junit.jupiter.api.Assertions.assertEquals;

import crappy.geometry.Aabb;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.geometry.Shape;
import crappy.math.Transform;
import crappy.math.Vec2;
import java.util.List;
import java.util.Random;
import org.junit.jupiter.api.Test;

class ShapeBoundsTest {
    @Test
    void allocationFreeBoundsEqualShapeBounds() {
        Shape[] shapes = {new CircleShape(new Vec2(0.3, -0.2), 0.4), PolygonShape.box(1, 0.5, new Vec2(1, 1), 0.3),
            PolygonShape.of(List.of(new Vec2(0, 0), new Vec2(2, 0), new Vec2(0.5, 1))),
            new EdgeShape(new Vec2(-1, 0.5), new Vec2(2, -1), 0.7), new LineShape(new Vec2(1, 1), new Vec2(-2, 3))};
        Random rnd = new Random(5);
        AabbSet set = new AabbSet();
        Pose pose = new Pose();
        for (int k = 0; k < 1000; k++) {
            Shape s = shapes[k % shapes.length];
            Transform t = Transform.of(rnd.nextDouble() * 10 - 5, rnd.nextDouble() * 10 - 5, rnd.nextDouble() * 7);
            set.clear();
            ShapeBounds.add(set, 0, s, pose.set(t), 0.25);
            Aabb expected = s.bounds(t).expand(0.25);
            assertEquals(expected.minX(), set.minX(0), 1e-12);
            assertEquals(expected.minY(), set.minY(0), 1e-12);
            assertEquals(expected.maxX(), set.maxX(0), 1e-12);
            assertEquals(expected.maxY(), set.maxY(0), 1e-12);
        }
    }
}
