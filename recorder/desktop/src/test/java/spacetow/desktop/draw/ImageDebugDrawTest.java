package spacetow.desktop.draw;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.draw.Layer;
import crappy.draw.Palette;
import crappy.draw.ScreenTransform;
import crappy.draw.SnapshotPainter;
import crappy.dynamics.Body;
import crappy.dynamics.BodyDef;
import crappy.dynamics.ConnectorDef;
import crappy.geometry.CircleShape;
import crappy.geometry.EdgeShape;
import crappy.geometry.LineShape;
import crappy.geometry.PolygonShape;
import crappy.math.Vec2;
import crappy.world.World;
import crappy.world.WorldConfig;
import crappy.world.WorldSnapshot;
import java.awt.image.BufferedImage;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.EnumSet;
import java.util.List;
import java.util.stream.Stream;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** Headless rendering of a snapshot: pixels where the transform puts them, hidden layers, atomic PNGs. */
class ImageDebugDrawTest {
    private static final int YELLOW = 0xffff00;
    private static final ScreenTransform VIEW = new ScreenTransform(50, 0, 1.5, 400, 300);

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
    void rendersShapesAndConnectorsWhereTheTransformPutsThem() {
        // Bounding boxes hidden: they are drawn last and would cover the outlines they touch.
        ImageDebugDraw draw = new ImageDebugDraw(VIEW, EnumSet.complementOf(EnumSet.of(Layer.AABBS)));
        SnapshotPainter.paint(scene(), draw);
        BufferedImage image = draw.image();
        assertTrue(near(image, VIEW.screenX(0.5), VIEW.screenY(2.0), Palette.DYNAMIC), "circle's right edge");
        assertTrue(near(image, VIEW.screenX(2.0), VIEW.screenY(0.0), Palette.STATIC), "the line");
        assertTrue(near(image, VIEW.screenX(0.0), VIEW.screenY(3.0), YELLOW), "connector at natural length");
        assertTrue(near(image, VIEW.screenX(3.3), VIEW.screenY(2.85), Palette.KINEMATIC), "box's right face");
        assertTrue(near(image, VIEW.screenX(0.125), VIEW.screenY(2.0), Palette.VELOCITY),
                "velocity line: 1 m/s × 0.25 s from the centre, half way along");
    }

    @Test
    void hiddenLayersAreNotDrawn() {
        ImageDebugDraw draw = new ImageDebugDraw(VIEW, EnumSet.of(Layer.SHAPES));
        SnapshotPainter.paint(scene(), draw);
        assertFalse(near(draw.image(), VIEW.screenX(0.0), VIEW.screenY(3.0), YELLOW), "connectors hidden");
        assertTrue(near(draw.image(), VIEW.screenX(0.5), VIEW.screenY(2.0), Palette.DYNAMIC), "shapes still shown");
    }

    @Test
    void writesAPngAtomically(@TempDir Path dir) throws Exception {
        ImageDebugDraw draw = new ImageDebugDraw(VIEW);
        SnapshotPainter.paint(scene(), draw);
        Path png = dir.resolve("scene.png");
        draw.writePng(png);
        BufferedImage back = ImageIO.read(png.toFile());
        assertEquals(400, back.getWidth());
        assertEquals(300, back.getHeight());
        assertEquals(draw.image().getRGB(200, 75), back.getRGB(200, 75));
        try (Stream<Path> files = Files.list(dir)) {
            assertEquals(List.of(png), files.toList(), "no temporary file left behind");
        }
    }

    /** True when {@code rgb} appears within one pixel of (x, y): strokes may round either way. */
    private static boolean near(BufferedImage image, double x, double y, int rgb) {
        for (int dx = -1; dx <= 1; dx++) {
            for (int dy = -1; dy <= 1; dy++) {
                int px = (int) Math.floor(x) + dx;
                int py = (int) Math.floor(y) + dy;
                if ((image.getRGB(px, py) & 0xffffff) == rgb) {
                    return true;
                }
            }
        }
        return false;
    }
}
