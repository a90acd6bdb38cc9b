package spacetow.trace;

/**
 * The trace a branched trace continues ({@code record --from-trace T --at N}): the parent's file
 * name (without directories), the SHA-256 of its bytes, and the update of the parent the branch
 * starts from. The branch's first message is a keyframe of that update; its updates are numbered
 * on from it, so they line up with the parent's.
 */
public record Parent(String file, String sha256, long update) {
    public Parent {
        if (update < 1) {
            throw new IllegalArgumentException("a branch starts after update 1 or later of its parent but was given "
                    + update);
        }
    }
}
