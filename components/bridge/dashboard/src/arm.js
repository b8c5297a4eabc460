// A schematic side view of the arm: the pitch joints (2 shoulder, 4 elbow, 6 wrist) as a planar
// chain, the state solid and the target dashed. Link lengths are drawing proportions, not the
// kinematics of eq. 3-7 (components/motion has those).
const kLinks = [
  { joint: "arm_joint2", length: 70 },
  { joint: "arm_joint4", length: 60 },
  { joint: "arm_joint6", length: 30 },
];

export class ArmView {
  constructor(canvas) {
    this.canvas = canvas;
  }

  chain(ctx, angles, style) {
    let x = 80, y = 150, heading = 0;  // the shoulder; 0 rad points forward (right)
    ctx.strokeStyle = style.color;
    ctx.setLineDash(style.dash);
    ctx.lineWidth = style.width;
    ctx.beginPath();
    ctx.moveTo(x, y);
    for (const link of kLinks) {
      heading -= angles[link.joint] ?? 0;
      x += link.length * Math.cos(heading);
      y += link.length * Math.sin(heading);
      ctx.lineTo(x, y);
    }
    ctx.stroke();
    ctx.setLineDash([]);
  }

  draw(targets, states) {
    const ctx = this.canvas.getContext("2d");
    ctx.clearRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.fillStyle = "#ccc";
    ctx.fillRect(40, 150, 80, 50);  // the body
    this.chain(ctx, targets, { color: "#d84", dash: [5, 4], width: 2 });
    this.chain(ctx, states, { color: "#36b", dash: [], width: 4 });
    // The head: yaw as an arrow from above, pitch as its tilt.
    const yaw = states.head_yaw ?? 0, pitch = states.head_pitch ?? 0;
    ctx.strokeStyle = "#333";
    ctx.beginPath();
    ctx.arc(290, 60, 25, 0, 2 * Math.PI);
    ctx.moveTo(290, 60);
    ctx.lineTo(290 + 35 * Math.sin(yaw), 60 - 35 * Math.cos(yaw));
    ctx.stroke();
    ctx.fillStyle = "#333";
    ctx.font = "11px sans-serif";
    ctx.fillText(`head yaw ${yaw.toFixed(2)} pitch ${pitch.toFixed(2)} rad`, 220, 110);
    ctx.fillText("solid: joint_states, dashed: targets (schematic)", 10, 215);
  }
}
