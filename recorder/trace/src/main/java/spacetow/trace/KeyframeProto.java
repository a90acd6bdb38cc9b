package spacetow.trace;

import crappy.dynamics.BodyState;
import crappy.dynamics.ConnectorState;
import crappy.dynamics.ContactSettings;
import crappy.dynamics.JointState;
import crappy.dynamics.JointsState;
import crappy.dynamics.SleepSettings;
import crappy.dynamics.SoftStep;
import crappy.dynamics.WarmStartState;
import crappy.math.Vec2;
import crappy.world.WorldConfig;
import crappy.world.WorldState;
import java.util.Locale;
import java.util.Optional;
import spacetow.game.SessionState;
import spacetow.trace.proto.Keyframe;
import spacetow.trace.proto.KeyframeBody;
import spacetow.trace.proto.KeyframeConfig;
import spacetow.trace.proto.KeyframeConnector;
import spacetow.trace.proto.KeyframeContact;
import spacetow.trace.proto.KeyframeContactSettings;
import spacetow.trace.proto.KeyframeJoint;
import spacetow.trace.proto.KeyframeSession;
import spacetow.trace.proto.KeyframeSleepSettings;
import spacetow.trace.proto.KeyframeSoftStep;
import spacetow.trace.proto.KeyframeWorld;
import spacetow.trace.proto.Point;

/**
 * A {@code /keyframes} message encoded by hand into the recorder's reused {@link ProtoBuffer}:
 * the bytes {@link KeyframeWorldProto#of} and {@link KeyframeSessionProto#of} give through the
 * generated builders (fields in number order, proto3's implicit presence, repeated scalars
 * packed, every set sub-message written even when empty), without building the message, its
 * builders or a copy of its bytes. The builders stay for format 1, whose JSON is written from the
 * message, and as the reference {@code HandEncodedKeyframeTest} compares these bytes with.
 */
final class KeyframeProto {
    private KeyframeProto() {
    }

    /** The keyframe after {@code update}: the world's state and, in game runs, the session's. */
    static void encode(long update, WorldState state, Optional<SessionState> session, ProtoBuffer out) {
        out.clear();
        out.uint64(Keyframe.UPDATE_FIELD_NUMBER, update);
        out.fixed64(Keyframe.HASH_FIELD_NUMBER, state.stateHash());
        int world = out.beginMessage(Keyframe.WORLD_FIELD_NUMBER);
        world(state, out);
        out.endMessage(world);
        if (session.isPresent()) {
            int mark = out.beginMessage(Keyframe.SESSION_FIELD_NUMBER);
            session(session.get(), out);
            out.endMessage(mark);
        }
    }

    private static void world(WorldState state, ProtoBuffer out) {
        out.uint64(KeyframeWorld.UPDATE_COUNT_FIELD_NUMBER, state.updateCount());
        out.dbl(KeyframeWorld.TIME_BASE_FIELD_NUMBER, state.timeBase());
        out.uint64(KeyframeWorld.TIME_BASE_COUNT_FIELD_NUMBER, state.timeBaseCount());
        out.dbl(KeyframeWorld.TIME_DELTA_T_FIELD_NUMBER, state.timeDeltaT());
        out.fixed64(KeyframeWorld.STATE_HASH_FIELD_NUMBER, state.stateHash());
        int config = out.beginMessage(KeyframeWorld.CONFIG_FIELD_NUMBER);
        config(state.config(), out);
        out.endMessage(config);
        out.uint32(KeyframeWorld.NEXT_BODY_ID_FIELD_NUMBER, state.dynamics().nextBodyId());
        out.uint32(KeyframeWorld.NEXT_CONNECTOR_ID_FIELD_NUMBER, state.dynamics().nextConnectorId());
        for (BodyState b : state.dynamics().bodies()) {
            int mark = out.beginMessage(KeyframeWorld.BODIES_FIELD_NUMBER);
            body(b, out);
            out.endMessage(mark);
        }
        for (ConnectorState c : state.dynamics().connectors()) {
            int mark = out.beginMessage(KeyframeWorld.CONNECTORS_FIELD_NUMBER);
            out.uint32(KeyframeConnector.ID_FIELD_NUMBER, c.connector().id());
            out.uint32(KeyframeConnector.BODY_A_FIELD_NUMBER, c.connector().bodyA().id());
            out.uint32(KeyframeConnector.BODY_B_FIELD_NUMBER, c.connector().bodyB().id());
            out.dbl(KeyframeConnector.LENGTH_FIELD_NUMBER, c.length());
            out.dbl(KeyframeConnector.TENSION_FIELD_NUMBER, c.tension());
            out.endMessage(mark);
        }
        for (WarmStartState.Point p : state.contacts().points()) {
            int mark = out.beginMessage(KeyframeWorld.CONTACTS_FIELD_NUMBER);
            contact(p, out);
            out.endMessage(mark);
        }
        JointsState joints = state.dynamics().joints();
        out.uint32(KeyframeWorld.NEXT_JOINT_ID_FIELD_NUMBER, joints.nextJointId());
        out.dbl(KeyframeWorld.JOINT_LAST_H_FIELD_NUMBER, joints.lastH());
        for (JointState j : joints.joints()) {
            int mark = out.beginMessage(KeyframeWorld.JOINTS_FIELD_NUMBER);
            out.uint32(KeyframeJoint.ID_FIELD_NUMBER, j.joint().id());
            out.packedDoubles(KeyframeJoint.IMPULSES_FIELD_NUMBER, j.impulses());
            out.endMessage(mark);
        }
    }

    /** As {@link KeyframeWorldProto#config(WorldConfig)}: contact and sleep settings only when not the default. */
    private static void config(WorldConfig config, ProtoBuffer out) {
        out.dbl(KeyframeConfig.GRAVITY_X_FIELD_NUMBER, config.gravity().x());
        out.dbl(KeyframeConfig.GRAVITY_Y_FIELD_NUMBER, config.gravity().y());
        out.dbl(KeyframeConfig.DELTA_T_FIELD_NUMBER, config.deltaT());
        out.uint32(KeyframeConfig.ITERATIONS_FIELD_NUMBER, config.iterations());
        out.uint32(KeyframeConfig.SUBSTEPS_FIELD_NUMBER, config.substeps());
        out.string(KeyframeConfig.INTEGRATOR_FIELD_NUMBER, config.integrator().name());
        ContactSettings contacts = config.contacts();
        if (!contacts.isDefault()) {
            int mark = out.beginMessage(KeyframeConfig.CONTACT_SETTINGS_FIELD_NUMBER);
            out.uint32(KeyframeContactSettings.VELOCITY_PASSES_FIELD_NUMBER, contacts.velocityPasses());
            out.uint32(KeyframeContactSettings.POSITION_PASSES_FIELD_NUMBER, contacts.positionPasses());
            out.string(KeyframeContactSettings.IMPULSE_TIMING_FIELD_NUMBER, contacts.timing().name());
            softStep(contacts.softStep(), out);
            out.endMessage(mark);
        }
        SleepSettings sleep = config.sleep();
        if (!sleep.isDefault()) {
            int mark = out.beginMessage(KeyframeConfig.SLEEP_SETTINGS_FIELD_NUMBER);
            out.bool(KeyframeSleepSettings.SLEEP_FIELD_NUMBER, sleep.enabled());
            out.dbl(KeyframeSleepSettings.LINEAR_TOLERANCE_FIELD_NUMBER, sleep.linearTolerance());
            out.dbl(KeyframeSleepSettings.ANGULAR_TOLERANCE_FIELD_NUMBER, sleep.angularTolerance());
            out.dbl(KeyframeSleepSettings.TIME_TO_SLEEP_FIELD_NUMBER, sleep.timeToSleep());
            out.endMessage(mark);
        }
    }

    /** As {@link KeyframeWorldProto}: the soft step only when it is not {@link SoftStep#OFF}. */
    private static void softStep(SoftStep soft, ProtoBuffer out) {
        if (soft.equals(SoftStep.OFF)) {
            return;
        }
        int mark = out.beginMessage(KeyframeContactSettings.SOFT_STEP_FIELD_NUMBER);
        out.bool(KeyframeSoftStep.ENABLED_FIELD_NUMBER, soft.enabled());
        out.dbl(KeyframeSoftStep.CONTACT_HERTZ_FIELD_NUMBER, soft.contactHertz());
        out.dbl(KeyframeSoftStep.CONTACT_DAMPING_RATIO_FIELD_NUMBER, soft.dampingRatio());
        out.dbl(KeyframeSoftStep.PUSH_OUT_SPEED_FIELD_NUMBER, soft.pushOutSpeed());
        out.bool(KeyframeSoftStep.RELAX_FIELD_NUMBER, soft.relax());
        out.endMessage(mark);
    }

    private static void body(BodyState b, ProtoBuffer out) {
        out.uint32(KeyframeBody.ID_FIELD_NUMBER, b.body().id());
        out.dbl(KeyframeBody.CENTER_X_FIELD_NUMBER, b.centerX());
        out.dbl(KeyframeBody.CENTER_Y_FIELD_NUMBER, b.centerY());
        out.dbl(KeyframeBody.ANGLE_FIELD_NUMBER, b.angle());
        out.dbl(KeyframeBody.VX_FIELD_NUMBER, b.vx());
        out.dbl(KeyframeBody.VY_FIELD_NUMBER, b.vy());
        out.dbl(KeyframeBody.ANGULAR_VELOCITY_FIELD_NUMBER, b.w());
        out.dbl(KeyframeBody.PENDING_FORCE_X_FIELD_NUMBER, b.pendingForceX());
        out.dbl(KeyframeBody.PENDING_FORCE_Y_FIELD_NUMBER, b.pendingForceY());
        out.dbl(KeyframeBody.PENDING_TORQUE_FIELD_NUMBER, b.pendingTorque());
        out.bool(KeyframeBody.POSITION_FROZEN_FIELD_NUMBER, b.positionFrozen());
        out.bool(KeyframeBody.ROTATION_FROZEN_FIELD_NUMBER, b.rotationFrozen());
        out.bool(KeyframeBody.INTANGIBLE_FIELD_NUMBER, b.intangible());
        out.uint32(KeyframeBody.TAGS_FIELD_NUMBER, b.tags());
        out.uint32(KeyframeBody.CAN_COLLIDE_WITH_FIELD_NUMBER, b.canCollideWith());
        out.bool(KeyframeBody.ASLEEP_FIELD_NUMBER, b.asleep());
        out.dbl(KeyframeBody.STILL_TIME_FIELD_NUMBER, b.stillTime());
    }

    private static void contact(WarmStartState.Point p, ProtoBuffer out) {
        out.fixed64(KeyframeContact.PAIR_KEY_FIELD_NUMBER, p.pairKey());
        out.uint32(KeyframeContact.FEATURE_ID_FIELD_NUMBER, p.featureId());
        out.dbl(KeyframeContact.NORMAL_IMPULSE_FIELD_NUMBER, p.normalImpulse());
        out.dbl(KeyframeContact.TANGENT_IMPULSE_FIELD_NUMBER, p.tangentImpulse());
        out.bool(KeyframeContact.ANCHORED_FIELD_NUMBER, p.anchored());
        out.dbl(KeyframeContact.ANCHOR_AX_FIELD_NUMBER, p.anchorAx());
        out.dbl(KeyframeContact.ANCHOR_AY_FIELD_NUMBER, p.anchorAy());
        out.dbl(KeyframeContact.ANCHOR_BX_FIELD_NUMBER, p.anchorBx());
        out.dbl(KeyframeContact.ANCHOR_BY_FIELD_NUMBER, p.anchorBy());
    }

    /** As {@link KeyframeSessionProto#of}: names in lower case, the crash site only when there is one. */
    private static void session(SessionState s, ProtoBuffer out) {
        out.uint32(KeyframeSession.UPDATE_FIELD_NUMBER, s.update());
        out.uint32(KeyframeSession.LEVEL_INDEX_FIELD_NUMBER, s.levelIndex());
        out.string(KeyframeSession.PHASE_FIELD_NUMBER, s.phase().name().toLowerCase(Locale.ROOT));
        out.sint32(KeyframeSession.SHIP_ID_FIELD_NUMBER, s.shipId());
        out.sint32(KeyframeSession.PAYLOAD_ID_FIELD_NUMBER, s.payloadId());
        out.packedUint32(KeyframeSession.DEBRIS_IDS_FIELD_NUMBER, s.debrisIds());
        out.sint32(KeyframeSession.ROPE_ID_FIELD_NUMBER, s.ropeId());
        out.dbl(KeyframeSession.ROPE_LENGTH_FIELD_NUMBER, s.ropeLength());
        out.bool(KeyframeSession.SHIP_FROZEN_FIELD_NUMBER, s.shipFrozen());
        out.bool(KeyframeSession.PAYLOAD_FROZEN_FIELD_NUMBER, s.payloadFrozen());
        if (s.crashSite() != null) {
            point(KeyframeSession.CRASH_SITE_FIELD_NUMBER, s.crashSite(), out);
        }
        out.int32(KeyframeSession.WIN_UPDATE_FIELD_NUMBER, s.winUpdate());
        out.dbl(KeyframeSession.LEVEL_FUEL_FIELD_NUMBER, s.levelFuel());
        out.dbl(KeyframeSession.TOTAL_FUEL_FIELD_NUMBER, s.totalFuel());
        for (String id : s.shownInterludes()) {
            out.stringPresent(KeyframeSession.SHOWN_INTERLUDES_FIELD_NUMBER, id);
        }
        point(KeyframeSession.CAMERA_CENTER_FIELD_NUMBER, s.cameraCenter(), out);
        out.string(KeyframeSession.CAMERA_TARGET_FIELD_NUMBER, s.cameraTarget().name().toLowerCase(Locale.ROOT));
        out.uint32(KeyframeSession.PREVIOUS_INPUT_FIELD_NUMBER, s.previousInput().bits());
        out.packedUint32(KeyframeSession.DEBRIS_BORN_FIELD_NUMBER, s.debrisBorn());
    }

    private static void point(int field, Vec2 v, ProtoBuffer out) {
        int mark = out.beginMessage(field);
        out.dbl(Point.X_FIELD_NUMBER, v.x());
        out.dbl(Point.Y_FIELD_NUMBER, v.y());
        out.endMessage(mark);
    }
}
