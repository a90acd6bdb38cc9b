package spacetow.desktop;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.awt.event.KeyEvent;
import org.junit.jupiter.api.Test;
import spacetow.desktop.Play.Screen;
import spacetow.desktop.PlayKeys.Action;

class PlayKeysTest {
    @Test
    void eachScreenHasItsKeys() {
        assertEquals(Action.START, PlayKeys.action(Screen.TITLE, KeyEvent.VK_ENTER));
        assertEquals(Action.SELECT, PlayKeys.action(Screen.TITLE, KeyEvent.VK_2));
        assertEquals(Action.TOGGLE_ASSIST, PlayKeys.action(Screen.TITLE, KeyEvent.VK_A));
        assertEquals(Action.PAUSE, PlayKeys.action(Screen.PLAYING, KeyEvent.VK_ESCAPE));
        assertEquals(Action.RESTART, PlayKeys.action(Screen.PLAYING, KeyEvent.VK_R));
        assertEquals(Action.RECORD_FROM_HERE, PlayKeys.action(Screen.PLAYING, KeyEvent.VK_F5));
        assertEquals(Action.NOTHING, PlayKeys.action(Screen.TITLE, KeyEvent.VK_F5));
        assertEquals(Action.RESUME, PlayKeys.action(Screen.PAUSED, KeyEvent.VK_P));
        assertEquals(Action.TITLE, PlayKeys.action(Screen.PAUSED, KeyEvent.VK_T));
        assertEquals(Action.QUIT, PlayKeys.action(Screen.PAUSED, KeyEvent.VK_Q));
        assertEquals(Action.CONTINUE, PlayKeys.action(Screen.OUTCOME, KeyEvent.VK_ENTER));
        assertEquals(Action.RESTART, PlayKeys.action(Screen.OUTCOME, KeyEvent.VK_R));
        for (Screen screen : Screen.values()) {
            assertEquals(Action.TOGGLE_KEYS, PlayKeys.action(screen, KeyEvent.VK_F1), screen.name());
        }
    }

    @Test
    void digitKeysSelectTheLevelOfTheirNumber() {
        assertEquals(0, PlayKeys.levelIndex(KeyEvent.VK_1));
        assertEquals(3, PlayKeys.levelIndex(KeyEvent.VK_4));
        assertEquals(Action.SELECT, PlayKeys.action(Screen.TITLE, KeyEvent.VK_4));
        assertEquals(Action.NOTHING, PlayKeys.action(Screen.PLAYING, KeyEvent.VK_4));
    }

    @Test
    void flyingKeysDoNothingToTheWindowWhilePlaying() {
        for (int key : new int[] {KeyEvent.VK_LEFT, KeyEvent.VK_A, KeyEvent.VK_UP, KeyEvent.VK_SPACE, KeyEvent.VK_Q}) {
            assertEquals(Action.NOTHING, PlayKeys.action(Screen.PLAYING, key));
        }
    }
}
