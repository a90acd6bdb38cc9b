package spacetow.level;

import java.util.ArrayList;
import java.util.Arrays;
import java.util.Collections;
import java.util.List;

/**
 * The fields a reader has asked one object for, in the order first asked: the list an unknown
 * field's message gives as expected. A reader asks every body of a scene the same questions in the
 * same order, so each list is a state in a tree shared by all the objects of a file, made the first
 * time a reader asks its way there and reached again, without making anything, by every object
 * asked the same: a million bodies make no list each. The states are as many as the readers' ways
 * through their questions, whatever the file holds, since every name asked is one the code names.
 * Deterministic: a state's next states are looked up by name in the order they were made, never
 * iterated in hash order.
 */
final class ExpectedFields {
    private static final String[] NO_NAMES = new String[0];
    private static final ExpectedFields[] NO_STATES = new ExpectedFields[0];

    private final ExpectedFields before;
    /** The field asked last, or null for the state before any question. */
    private final String last;
    /** The fields asked next from this state so far, and the state each one leads to. */
    private String[] askedNext = NO_NAMES;
    private ExpectedFields[] next = NO_STATES;
    private int ways;

    private ExpectedFields(ExpectedFields before, String last) {
        this.before = before;
        this.last = last;
    }

    /** The state of an object not yet asked anything; one per file. */
    static ExpectedFields nothing() {
        return new ExpectedFields(null, null);
    }

    /** The state after asking for {@code field} too: this one if it was asked before. */
    ExpectedFields with(String field) {
        for (int i = 0; i < ways; i++) {
            if (askedNext[i].equals(field)) {
                return next[i];
            }
        }
        ExpectedFields after = contains(field) ? this : new ExpectedFields(this, field);
        if (ways == askedNext.length) {
            askedNext = Arrays.copyOf(askedNext, Math.max(2, 2 * ways));
            next = Arrays.copyOf(next, askedNext.length);
        }
        askedNext[ways] = field;
        next[ways++] = after;
        return after;
    }

    boolean contains(String field) {
        for (ExpectedFields state = this; state.last != null; state = state.before) {
            if (state.last.equals(field)) {
                return true;
            }
        }
        return false;
    }

    /** The fields asked for, in the order first asked. */
    List<String> names() {
        List<String> names = new ArrayList<>();
        for (ExpectedFields state = this; state.last != null; state = state.before) {
            names.add(state.last);
        }
        Collections.reverse(names);
        return names;
    }
}
