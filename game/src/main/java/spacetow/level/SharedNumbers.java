package spacetow.level;

import com.fasterxml.jackson.core.JsonParser;
import java.io.IOException;

/**
 * The values of one file's short numbers, each worked out once: a scene's many bodies repeat the
 * same radii, densities and coordinates, and turning the characters into a double (which makes a
 * string and a parse buffer each time) is then done once per distinct text. Exact: the value kept
 * for a text is the one the parser gave for it the first time, and the parser's value is a
 * function of the text alone.
 */
final class SharedNumbers {
    private final SharedTexts texts = new SharedTexts();
    private final double[] values = new double[SharedTexts.SLOTS];
    private final boolean[] known = new boolean[SharedTexts.SLOTS];

    /** The value of the number token {@code p} is at. */
    double of(JsonParser p) throws IOException {
        int slot = texts.slot(p.getTextCharacters(), p.getTextOffset(), p.getTextLength());
        if (slot < 0) {
            return p.getDoubleValue();
        }
        if (!known[slot]) {
            values[slot] = p.getDoubleValue();
            known[slot] = true;
        }
        return values[slot];
    }
}
