package spacetow.input;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.SplittableRandom;
import org.junit.jupiter.api.Test;

class InputScriptTest {
    @Test
    void runLengthSegmentsExpandToOneFramePerUpdate() {
        InputScript script = InputScript.parse("s.txt", """
                # take off
                3 up+left   # climb while turning
                2 none

                1 tow
                """);
        assertEquals(6, script.size());
        assertEquals(new InputFrame(true, false, true, false, false), script.frame(0));
        assertEquals(InputFrame.NONE, script.frame(3));
        assertEquals(new InputFrame(false, false, false, true, false), script.frame(5));
    }

    @Test
    void aliasesAndCaseAreAccepted() {
        InputScript script = InputScript.parse("s.txt", "1 W+A+Space\n1 thrust+d+any\n");
        assertEquals(new InputFrame(true, false, true, true, false), script.frame(0));
        assertEquals(new InputFrame(false, true, true, false, true), script.frame(1));
    }

    @Test
    void writerMergesRunsInCanonicalOrder() {
        InputScript script = InputScript.parse("s.txt", "2 left+up\n3 left+thrust\n1 any\n");
        assertEquals("5 left+up\n1 any\n", script.toText());
    }

    @Test
    void writeThenParseGivesTheSameFrames() {
        SplittableRandom random = new SplittableRandom(42);
        List<InputFrame> frames = new ArrayList<>();
        for (int i = 0; i < 2000; i++) {
            InputFrame frame = InputFrame.ofBits(random.nextInt(32));
            int run = 1 + random.nextInt(5);
            for (int r = 0; r < run; r++) {
                frames.add(frame);
            }
        }
        String text = InputScriptWriter.write(frames);
        assertEquals(frames, InputScript.parse("r.txt", text).frames());
        assertEquals(text, InputScript.parse("r.txt", text).toText());
    }

    @Test
    void anyKeyCoversEveryControlAndDirectionalOnlyMovingOnes() {
        assertFalse(InputFrame.NONE.anyKey());
        for (Control c : Control.values()) {
            assertTrue(InputFrame.NONE.with(c).anyKey(), c.name());
        }
        assertFalse(InputFrame.NONE.with(Control.TOW).directional());
        assertFalse(InputFrame.NONE.with(Control.OTHER).directional());
        assertTrue(InputFrame.NONE.with(Control.THRUST).directional());
    }

    @Test
    void bitsRoundTripAndRejectUnknownBits() {
        for (int bits = 0; bits < 32; bits++) {
            assertEquals(bits, InputFrame.ofBits(bits).bits());
        }
        assertThrows(IllegalArgumentException.class, () -> InputFrame.ofBits(32));
    }

    @Test
    void emptyScriptHasNoFrames() {
        assertEquals(0, InputScript.parse("e.txt", "# nothing\n\n").size());
    }

    @Test
    void byteOrderMarkAndWindowsLineEndingsAreAccepted() {
        InputScript script = InputScript.parse("bom.txt", "\uFEFF2 up\r\n1 none\r\n");
        assertEquals(3, script.size());
        assertEquals(InputFrame.NONE.with(Control.THRUST), script.frame(1));
    }
}
