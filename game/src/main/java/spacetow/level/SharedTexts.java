package spacetow.level;

/**
 * The short strings of one file, each held once: a scene's many bodies repeat the same kinds and
 * names, and each is then one string, looked up from the parser's characters without making a
 * string to look it up with. An open-addressing table at most half full, so a lookup always ends
 * at an empty slot; only looked up, never iterated.
 */
final class SharedTexts {
    /** Texts up to this long are shared: names and kinds; a longer one is made each time. */
    static final int MAX_CHARS = 24;
    /** How many distinct texts are shared at most, so the sharing itself stays small. */
    private static final int CAPACITY = 4096;

    private final String[] table = new String[2 * CAPACITY];
    private int size;

    /** The text of {@code length} characters of {@code chars} from {@code start}, the same string each time when short. */
    String of(char[] chars, int start, int length) {
        if (length > MAX_CHARS) {
            return new String(chars, start, length);
        }
        int hash = 0;
        for (int i = start; i < start + length; i++) {
            hash = 31 * hash + chars[i];
        }
        int mask = table.length - 1;
        for (int slot = (hash ^ hash >>> 16) & mask;; slot = (slot + 1) & mask) {
            String held = table[slot];
            if (held == null) {
                String text = new String(chars, start, length);
                if (size < CAPACITY) {
                    table[slot] = text;
                    size++;
                }
                return text;
            }
            if (sameText(held, chars, start, length)) {
                return held;
            }
        }
    }

    private static boolean sameText(String held, char[] chars, int start, int length) {
        if (held.length() != length) {
            return false;
        }
        for (int i = 0; i < length; i++) {
            if (held.charAt(i) != chars[start + i]) {
                return false;
            }
        }
        return true;
    }
}
