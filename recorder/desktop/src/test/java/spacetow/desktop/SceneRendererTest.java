package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;

import java.awt.image.BufferedImage;
import java.nio.file.Path;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import spacetow.trace.TraceReader;

class SceneRendererTest {
    @TempDir
    Path dir;

    private ViewFrame frame(int level, long update) throws Exception {
        TracePlayback playback = new TracePlayback(TraceReader.read(
                TestTraces.record(level, "level" + level + "-complete.txt", update, 0, dir.resolve(level + ".mcap"))));
        playback.seek(update);
        return playback.frame("");
    }

    private static int[] pixels(BufferedImage image) {
        return image.getRGB(0, 0, image.getWidth(), image.getHeight(), null, 0, image.getWidth());
    }

    @Test
    void aRendererReusedAcrossALevelChangeDrawsWhatAFreshOneDraws() throws Exception {
        ViewFrame first = frame(1, 50);
        ViewFrame second = frame(2, 50);
        SceneRenderer reused = new SceneRenderer();
        reused.image(320, 180, first, RenderOptions.PLAIN);
        assertArrayEquals(pixels(new SceneRenderer().image(320, 180, second, RenderOptions.PLAIN)),
                pixels(reused.image(320, 180, second, RenderOptions.PLAIN)));
    }

    @Test
    void theDebugOverlayAddsToThePictureAndBarsFillTheRest() throws Exception {
        ViewFrame f = frame(1, 50);
        int[] plain = pixels(new SceneRenderer().image(400, 400, f, RenderOptions.PLAIN));
        int[] debug = pixels(new SceneRenderer().image(400, 400, f, RenderOptions.PLAIN.withDebug(true)));
        assertFalse(java.util.Arrays.equals(plain, debug));
        // 400 × 400 holds a 400 × 225 view: the top and bottom 87 rows are black bars.
        assertEquals(0xff000000, plain[10 * 400 + 200]);
        assertEquals(0xff000000, plain[390 * 400 + 200]);
    }
}
