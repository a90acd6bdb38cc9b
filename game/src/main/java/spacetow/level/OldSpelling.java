package spacetow.level;

/**
 * A value a scene or level file gives in an earlier spelling that still reads for now
 * ({@code SEMI_IMPLICIT_EULER}, {@code thisIteration}, {@code partialTanh}): where it is, as
 * written, and its current kebab-case spelling. The readers only collect these; saying so is the
 * caller's business.
 */
public record OldSpelling(String file, int line, int column, String old, String current) {
    /** {@code file:line:col}, as error messages name a place in a file. */
    public String location() {
        return file + ":" + line + ":" + column;
    }
}
