package spacetow.level;

/**
 * The short texts of one file, each held once: a scene's many bodies repeat the same kinds, names
 * and numbers, and each is then one string, looked up from the parser's characters without making
 * a string to look it up with. An open-addressing table at most half full, so a lookup always ends
 * at an empty slot; only looked up, never iterated.
 */
final class SharedTexts {
    /** Texts up to this long are shared: names, kinds and short numbers; a longer one is made each time. */
    static final int MAX_CHARS = 24;
    /** How many distinct texts are shared at most, so the sharing itself stays small. */
    private static final int CAPACITY = 4096;
    /** How many slots the table has: {@link #slot} is below this. */
    static final int SLOTS = 2 * CAPACITY;

    private final String[] table = new String[SLOTS];
    private int size;

    /** The text of {@code length} characters of {@code chars} from {@code start}, the same string each time when short. */
    String of(char[] chars, int start, int length) {
        int slot = slot(chars, start, length);
        return slot >= 0 ? table[slot] : new String(chars, start, length);
    }

    /**
     * The slot holding the text (put there if it was not, and there is room), the same for equal
     * texts; -1 for a text longer than {@link #MAX_CHARS} or a new one once the table is full.
     */
    int slot(char[] chars, int start, int length) {
        if (length > MAX_CHARS) {
            return -1;
        }
        int hash = 0;
        for (int i = start; i < start + length; i++) {
            hash = 31 * hash + chars[i];
        }
        int mask = table.length - 1;
        for (int slot = (hash ^ hash >>> 16) & mask;; slot = (slot + 1) & mask) {
            String held = table[slot];
            if (held == null) {
                if (size == CAPACITY) {
                    return -1;
                }
                table[slot] = new String(chars, start, length);
                size++;
                return slot;
            }
            if (sameText(held, chars, start, length)) {
                return slot;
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
