package crappy.draw;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.dynamics.SleepSettings;
import crappy.geometry.Aabb;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import java.util.ArrayList;
import java.util.EnumSet;
import java.util.List;
import java.util.Set;
import org.junit.jupiter.api.Test;

/** Connector hues, the world-to-screen transform, layer toggles and the asleep colour. */
class DebugDrawTest {
    private static final int YELLOW = 0xffff00;
    private static final ScreenTransform VIEW = new ScreenTransform(50, 0, 1.5, 400, 300);

    @Test
    void connectorHueIsYellowAtRestRedAtHalfGreenAtOneAndAHalf() {
        assertEquals(YELLOW, ConnectorHue.rgb(1.0));
        assertEquals(0xff0000, ConnectorHue.rgb(0.5));
        assertEquals(0x00ff00, ConnectorHue.rgb(1.5));
        assertEquals(0xff0000, ConnectorHue.rgb(0.1), "clamped below half");
        assertEquals(0x00ff00, ConnectorHue.rgb(40.0), "clamped above 1.5");
        assertEquals(0x00ff00, ConnectorHue.rgb(Double.POSITIVE_INFINITY));
        assertEquals(0xff8000, ConnectorHue.rgb(0.75), "half way to red: orange");
        assertEquals(0x80ff00, ConnectorHue.rgb(1.25), "half way to green: chartreuse");
        assertEquals(ConnectorHue.UNDEFINED, ConnectorHue.rgb(Double.NaN));
    }

    @Test
    void screenTransformFlipsYAndRoundTrips() {
        assertEquals(200.0, VIEW.screenX(0.0));
        assertEquals(150.0, VIEW.screenY(1.5));
        assertEquals(100.0, VIEW.screenY(2.5), "up in the world is up the screen");
        assertEquals(0.7, VIEW.worldX(VIEW.screenX(0.7)), 1e-12);
        assertEquals(-3.1, VIEW.worldY(VIEW.screenY(-3.1)), 1e-12);
        ScreenTransform fit = ScreenTransform.fit(new Aabb(-4, -1, 4, 3), 400, 300, 10);
        assertEquals(Math.min(380 / 8.0, 280 / 4.0), fit.pixelsPerMetre());
        assertEquals(1.0, fit.centerY());
    }

    @Test
    void screenTransformRejectsNonFiniteCameras() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class,
                () -> new ScreenTransform(50, Double.NaN, 0, 100, 100));
        assertTrue(e.getMessage().contains("screen center must be finite but was (NaN, 0.0)"), e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> new ScreenTransform(0, 0, 0, 100, 100));
        assertThrows(IllegalArgumentException.class, () -> new ScreenTransform(Double.POSITIVE_INFINITY, 0, 0, 1, 1));
        assertThrows(IllegalArgumentException.class, () -> new ScreenTransform(1, 0, 0, 0, 100));
    }

    private static WorldSnapshot scene() {
        World world = new World(WorldConfig.DEFAULT.withGravity(0, 0));
        world.addBody(BodyDef.staticBody(new LineShape(new Vec2(-4, 0), new Vec2(4, 0))));
        world.addBody(BodyDef.staticBody(new EdgeShape(new Vec2(-4, -1), new Vec2(4, -1), 0.2)));
        world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(0, 2).withVelocity(1, 0));
        Body post = world.addBody(BodyDef.staticBody(CircleShape.of(0.1)).withPosition(-3, 3));
        Body box = world.addBody(BodyDef.kinematic(PolygonShape.box(0.3, 0.3)).withPosition(3, 3));
        world.addConnector(ConnectorDef.between(post, box, 0.0));
        world.update(WorldConfig.DEFAULT.withGravity(0, 0).withIterations(1).withSubsteps(1).withDeltaT(1e-9));
        return world.snapshot();
    }

    @Test
    void everyLayerReachesTheDrawingPrimitives() {
        List<Integer> colours = coloursDrawn(scene(), EnumSet.allOf(Layer.class));
        assertEquals(5, count(colours, Palette.AABB), "one box per body");
        assertEquals(1, count(colours, Palette.EDGE_NORMAL), "one edge");
        assertEquals(1, count(colours, Palette.INCIRCLE), "one polygon");
        assertEquals(2, count(colours, Palette.VELOCITY), "moving bodies only");
        assertEquals(5, count(colours, Palette.ORIENTATION));
        assertEquals(1, count(colours, YELLOW));
    }

    /** Colours of the shapes drawn, one per body in id order. */
    private static List<Integer> shapeColours(WorldSnapshot snapshot) {
        return coloursDrawn(snapshot, EnumSet.of(Layer.SHAPES));
    }

    /** The colour of every primitive drawn for {@code snapshot} with {@code layers} shown, in drawing order. */
    private static List<Integer> coloursDrawn(WorldSnapshot snapshot, Set<Layer> layers) {
        List<Integer> colours = new ArrayList<>();
        DebugDraw recorder = new DebugDraw() {
            @Override
            public ScreenTransform screenTransform() {
                return VIEW;
            }

            @Override
            public boolean shows(Layer layer) {
                return layers.contains(layer);
            }

            @Override
            public void drawLine(double x1, double y1, double x2, double y2, int rgb) {
                colours.add(rgb);
            }

            @Override
            public void drawCircle(double cx, double cy, double radius, int rgb) {
                colours.add(rgb);
            }

            @Override
            public void drawPolygon(double[] xs, double[] ys, int count, int rgb) {
                colours.add(rgb);
            }
        };
        SnapshotPainter.paint(snapshot, recorder);
        return colours;
    }

    @Test
    void anAsleepBodyIsDrawnDimmedAndAnAwakeOneAsUsual() {
        World world = new World(WorldConfig.DEFAULT.withSleep(SleepSettings.ON));
        world.addBody(BodyDef.staticBody(PolygonShape.box(5.0, 0.5)).withPosition(0.0, -0.5));
        Body resting = world.addBody(BodyDef.dynamic(PolygonShape.box(0.5, 0.5)).withPosition(0.0, 0.5));
        Body falling = world.addBody(BodyDef.dynamic(CircleShape.of(0.5)).withPosition(20.0, 1000.0));
        for (int i = 0; i < 500 && !resting.isAsleep(); i++) {
            world.update();
        }
        assertTrue(resting.isAsleep() && !falling.isAsleep(), "the resting box sleeps, the falling ball does not");
        assertEquals(List.of(Palette.STATIC, Palette.ASLEEP, Palette.DYNAMIC), shapeColours(world.snapshot()));
    }

    private static long count(List<Integer> colours, int rgb) {
        return colours.stream().filter(c -> c == rgb).count();
    }
}
