package spacetow.desktop;

import java.awt.event.KeyEvent;

/**
 * What a key means on each screen of the game window (the game's own flying keys go to the
 * {@link KeySampler} instead). One table, so that the keys card, the docs and the window agree.
 */
final class PlayKeys {
    /** What the window does. */
    enum Action {
        NOTHING, TOGGLE_KEYS, PREVIOUS_LEVEL, NEXT_LEVEL, SELECT, TOGGLE_ASSIST, START, PAUSE,
        RESUME, RESTART, TITLE, CONTINUE, QUIT, RECORD_FROM_HERE
    }

    private PlayKeys() {
    }

    /** The level (0-based) a digit key selects on the title screen: 1 selects the first. */
    static int levelIndex(int keyCode) {
        if (keyCode < KeyEvent.VK_1 || keyCode > KeyEvent.VK_9) {
            throw new IllegalArgumentException("not a level key: " + KeyEvent.getKeyText(keyCode));
        }
        return keyCode - KeyEvent.VK_1;
    }

    /** The action of {@code keyCode} on {@code screen}. */
    static Action action(Play.Screen screen, int keyCode) {
        if (keyCode == KeyEvent.VK_H || keyCode == KeyEvent.VK_F1) {
            return Action.TOGGLE_KEYS;
        }
        return switch (screen) {
            case TITLE -> switch (keyCode) {
                case KeyEvent.VK_UP, KeyEvent.VK_W -> Action.PREVIOUS_LEVEL;
                case KeyEvent.VK_DOWN, KeyEvent.VK_S -> Action.NEXT_LEVEL;
                case KeyEvent.VK_1, KeyEvent.VK_2, KeyEvent.VK_3, KeyEvent.VK_4, KeyEvent.VK_5, KeyEvent.VK_6,
                        KeyEvent.VK_7, KeyEvent.VK_8, KeyEvent.VK_9 -> Action.SELECT;
                case KeyEvent.VK_A -> Action.TOGGLE_ASSIST;
                case KeyEvent.VK_ENTER, KeyEvent.VK_SPACE -> Action.START;
                case KeyEvent.VK_Q, KeyEvent.VK_ESCAPE -> Action.QUIT;
                default -> Action.NOTHING;
            };
            case PLAYING -> switch (keyCode) {
                case KeyEvent.VK_ESCAPE, KeyEvent.VK_P -> Action.PAUSE;
                case KeyEvent.VK_R -> Action.RESTART;
                case KeyEvent.VK_F5 -> Action.RECORD_FROM_HERE;
                default -> Action.NOTHING;
            };
            case PAUSED -> switch (keyCode) {
                case KeyEvent.VK_ESCAPE, KeyEvent.VK_P, KeyEvent.VK_ENTER -> Action.RESUME;
                case KeyEvent.VK_R -> Action.RESTART;
                case KeyEvent.VK_T -> Action.TITLE;
                case KeyEvent.VK_Q -> Action.QUIT;
                default -> Action.NOTHING;
            };
            case OUTCOME -> switch (keyCode) {
                case KeyEvent.VK_ENTER -> Action.CONTINUE;
                case KeyEvent.VK_R -> Action.RESTART;
                case KeyEvent.VK_ESCAPE, KeyEvent.VK_T -> Action.TITLE;
                case KeyEvent.VK_Q -> Action.QUIT;
                default -> Action.NOTHING;
            };
            case QUITTING -> Action.NOTHING;
        };
    }
}
