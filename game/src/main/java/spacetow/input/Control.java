package spacetow.input;

import java.util.List;
import java.util.Locale;

/**
 * One control of the game and its names in input scripts. The first name is the one scripts are
 * written with; the others are accepted when reading, so that a script can say what the player
 * pressed ({@code space}) or what it does ({@code tow}).
 */
public enum Control {
    LEFT("left", "a"),
    RIGHT("right", "d"),
    THRUST("up", "thrust", "w"),
    TOW("tow", "space"),
    OTHER("any");

    private final List<String> names;

    Control(String... names) {
        this.names = List.of(names);
    }

    /** The name written by {@link InputScriptWriter}. */
    public String scriptName() {
        return names.get(0);
    }

    /** The control called {@code name} (case-insensitive), or null. */
    static Control byName(String name) {
        String lower = name.toLowerCase(Locale.ROOT);
        for (Control c : values()) {
            if (c.names.contains(lower)) {
                return c;
            }
        }
        return null;
    }

    /** "left, right, up, tow, any" for error messages. */
    static String allNames() {
        StringBuilder sb = new StringBuilder();
        for (Control c : values()) {
            if (sb.length() > 0) {
                sb.append(", ");
            }
            sb.append(c.scriptName());
        }
        return sb.toString();
    }
}
