package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.awt.image.BufferedImage;
import java.io.IOException;
import java.nio.file.Files;
import java.nio.file.Path;
import javax.imageio.ImageIO;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.level.LevelCatalog;
import spacetow.level.LevelDef;
import spacetow.trace.Trace;
import spacetow.trace.TraceReader;

/**
 * The pictures in docs/levels.md and docs/desktop.md: every shipped level has one, drawn by the
 * headless renderer from a trace of its fixture script (docs/desktop.md also shows the icon and
 * two debug and interlude views made here). {@code -Ddocs.pictures.update=true}
 * redraws them (refused under CI); otherwise the test checks that each exists and is a picture of
 * the expected size.
 */
class LevelPicturesTest {
    private static final int WIDTH = 640;
    private static final int HEIGHT = 360;

    @TempDir
    Path dir;

    private static Path images() {
        return Path.of(System.getProperty("spacetow.repo.root", "..")).resolve("docs/images");
    }

    @Test
    void everyLevelHasAPictureInTheDocs() throws IOException {
        boolean update = Boolean.getBoolean("docs.pictures.update") && !"true".equals(System.getenv("CI"));
        if (update) {
            redraw();
        }
        for (LevelDef level : LevelCatalog.shipped().levels()) {
            Path png = images().resolve(level.id() + ".png");
            assertTrue(Files.exists(png), png + " is missing: run with -Ddocs.pictures.update=true");
            BufferedImage image = ImageIO.read(png.toFile());
            assertEquals(WIDTH, image.getWidth(), png.toString());
            assertEquals(HEIGHT, image.getHeight(), png.toString());
        }
    }

    private void redraw() throws IOException {
        Files.createDirectories(images());
        LevelCatalog catalog = LevelCatalog.shipped();
        for (int n = 1; n <= catalog.size(); n++) {
            String id = catalog.level(n - 1).id();
            Trace trace = TraceReader.read(TestTraces.record(n, id + "-complete.txt", 1, 0, dir.resolve(id + ".mcap")));
            write(FrameRender.render(trace, 1, WIDTH, HEIGHT, false, true), id + ".png");
        }
        Trace level1 = TraceReader.read(TestTraces.record(1, "level1-complete.txt", 1000, 0, dir.resolve("l1.mcap")));
        write(FrameRender.render(level1, 1000, WIDTH, HEIGHT, true, false), "level1-debug.png");
        Trace level3 = TraceReader.read(TestTraces.record(3, "level3-complete.txt", 400, 0, dir.resolve("l3.mcap")));
        write(FrameRender.render(level3, 400, WIDTH, HEIGHT, false, false), "level3-interlude.png");
        write(FrameRender.render(level1, 780, WIDTH, HEIGHT, false, false), "hud-tow-in-range.png");
        Trace won = TraceReader.read(TestTraces.record(1, "level1-complete.txt", 1750, 0, dir.resolve("won.mcap")));
        write(FrameRender.render(won, 1750, WIDTH, HEIGHT, false, false), "hud-level-complete.png");
        write(GameIcon.image(128), "icon.png");
    }

    private static void write(BufferedImage image, String name) throws IOException {
        Path target = images().resolve(name);
        Path temp = Files.createTempFile(images(), "." + name, ".tmp");
        try {
            ImageIO.write(image, "png", temp.toFile());
            Files.move(temp, target, java.nio.file.StandardCopyOption.REPLACE_EXISTING);
        } finally {
            Files.deleteIfExists(temp);
        }
    }
}
